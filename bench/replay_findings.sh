#!/usr/bin/env bash
# The replay column of docs/findings.md: each counterexample the findings
# list, written by the checker and replayed with the real controller in
# Box2D (morphcheck replay, issue 9). Prints one line per finding and seed:
# the outcome, then the monitor's words (reproduced) or the divergence and
# the world rule (not reproduced).
#
#   bench/replay_findings.sh [MORPHCHECK] [SEEDS] [DIR]
#
# SEEDS defaults to "1 2 3 4 5"; DIR (default a temporary directory) keeps the
# traces and outcomes.jsonl (one replay per line, with its finding, seed and
# trace: bench/replay_agreement.py --findings reads it).
set -uo pipefail
bin=${1:-build/release/cli/morphcheck}
seeds=${2:-1 2 3 4 5}
dir=${3:-$(mktemp -d)}
mkdir -p "$dir"
: > "$dir/outcomes.jsonl"
all="ir-loss,bus-loss,stall,dock-fail,crosstalk,death"
run() {
  local id=$1
  shift
  local trace="$dir/$id.json"
  "$bin" check "$@" --trace "$trace" -q --time-limit 120 > /dev/null 2>&1
  if [ ! -s "$trace" ]; then
    echo "$id: no counterexample"
    return
  fi
  for seed in $seeds; do
    "$bin" replay "$trace" --seed "$seed" --json | python3 -c '
import json, sys
r = json.load(sys.stdin)
with open(sys.argv[3], "a") as out:
    out.write(json.dumps(dict(r, id=sys.argv[1], seed=sys.argv[2], trace_file=sys.argv[4])) + "\n")
why = r["monitor"] if r["outcome"] == "reproduced" else (r["error"] if r["outcome"] == "error" else
      "step %s: %s | rule: %s" % (r["diverged_step"], r["physics"], r["world_rule"]))
print("%s seed %s: %s (%s, %d of %d steps): %s" % (sys.argv[1], sys.argv[2], r["outcome"], r["property"],
      r["steps_followed"], r["steps"], why))' "$id" "$seed" "$dir/outcomes.jsonl" "$trace"
  done
}
run F3 organism2 --strategy single -k 2 --faults jostle --property lock-on-sender
run F4 organism2 --strategy single -k 2 --faults jostle --property no-deadlock
run F5 B0 --strategy single --faults ir-loss:docking-ready --property no-deadlock
run F7 organism2 --strategy multiple --faults crosstalk --property lock-on-sender
run F8 B0 --strategy single --faults death --property no-deadlock
run F9-bus organism2 --strategy single --faults bus-loss --property no-deadlock
run F9-dock organism2 --strategy single --faults dock-fail --property no-deadlock
run F9-stall organism2 --strategy single --faults stall --property lock-on-sender
run F10-dl B0 --strategy single -k 2 --faults ir-loss:docking-ready,jostle --property no-deadlock
run F10-aa B0 --strategy single -k 2 --faults ir-loss:docking-ready --property always-assemblable
run F10-ea B0 --strategy single -k 2 --faults ir-loss:docking-ready,jostle --property eventually-assembled --fairness strong
run F11-aa B0 --strategy single -k 2 --faults ir-loss:docking-ready --no-jostling --property always-assemblable
run F11-ea B0 --strategy single -k 2 --faults ir-loss:docking-ready --no-jostling --property eventually-assembled
run F11-perm B0 --strategy single -k 2 --faults ir-loss:docking-ready --no-jostling --world permissive --property no-deadlock
run F12 B0 --strategy single -k 2 --no-jostling --property eventually-assembled --fairness none
run H1 organism1 --strategy single --variant hardened --faults "$all" --property no-deadlock
run H4 organism1 --strategy single --variant hardened --faults "$all" --world permissive --property no-double-docking
run H5 B0 --strategy single -k 2 --variant hardened --faults jostle --property eventually-assembled
run A1 organism2 --strategy single -k 2 --world permissive --property no-double-docking
run A2 BBLL0000L0 --strategy multiple -k 2 --world permissive --property no-overlap
run A4 organism2 --strategy single -k 2 --world permissive --faults jostle --property no-deadlock
