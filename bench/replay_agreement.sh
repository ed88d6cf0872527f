#!/usr/bin/env bash
# How often the Box2D replay reproduces the checker's counterexamples, over a
# population nobody picked to pass: every counterexample of
# `sweep --max-robots N --replay` (shapes of 1..N robots, both strategies),
# under each fault set, in both worlds, for each K. Prints one row per K and
# world: counterexamples, reproduced (the controller as `simulate` runs it),
# reproduced with named settings (a setting simulate does not have, or an
# injected fault), not reproduced (and the world rules named), errors; then
# the misses by cause. With RULES (bench/conformance_table.py --rules-json of
# a conformance bench), also the agreement table (bench/replay_agreement.py):
# per K and world, reproduced or not against whether the trace uses only
# rules physics took, and every disagreement with its cause.
#
#   bench/replay_agreement.sh [MORPHCHECK] [KS] [MAX_ROBOTS] [OUT_DIR] [RULES]
#
# KS defaults to "1 2 3"; MAX_ROBOTS to 3; OUT_DIR (default a temporary
# directory) keeps each sweep's JSON. A sweep that does not finish within
# its time limit leaves its cases incomplete: they have no counterexample
# and are not counted.
set -uo pipefail
bin=${1:-build/release/cli/morphcheck}
ks=${2:-1 2 3}
max_robots=${3:-3}
out=${4:-$(mktemp -d)}
rules=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
jobs=${JOBS:-2}
time_limit=${TIME_LIMIT:-60}
mkdir -p "$out"
faults=(none ir-loss ir-loss:docking-ready stall dock-fail death bus-loss)
for k in $ks; do
  for f in "${faults[@]}"; do
    file="$out/k$k-${f//:/_}.json"
    [ -s "$file" ] && continue
    nice "$bin" sweep --max-robots "$max_robots" -k "$k" --world exclusive,permissive --faults "$f" --replay \
      --traces "$out/tr-k$k-${f//:/_}" --json -q -j "$jobs" --time-limit "$time_limit" > "$file" \
      2> "$out/k$k-${f//:/_}.err"
  done
done
python3 - "$out" <<'EOF'
import collections, glob, json, sys
rows = collections.OrderedDict()
misses = collections.Counter()
for path in sorted(glob.glob(sys.argv[1] + "/k*.json")):
    try:
        j = json.load(open(path))
    except ValueError:
        print("unreadable:", path)
        continue
    for o in j.get("replay", {}).get("outcomes", []):
        inst = o.get("configuration", {}).get("instance", {})
        key = (inst.get("free_robots", "?"), inst.get("world", "?"))
        r = rows.setdefault(key, collections.Counter())
        r["n"] += 1
        v = o.get("verdict", o.get("outcome"))
        if v == "reproduced":
            r["plain"] += 1
        elif v == "reproduced with named settings":
            r["named"] += 1
        elif v == "not reproduced":
            r["miss"] += 1
            rule = o.get("world_rule", "?")
            if rule.startswith("none of model.md"):
                # The model's own choice: the words after the colon say which.
                rule = "model: " + rule.split(": ", 1)[-1].split(";")[0][:70]
            else:
                rule = rule.split(":")[0].split(" (")[0]
            misses[(key, rule)] += 1
        else:
            r["error"] += 1
print("| K | world | counterexamples | reproduced | with named settings | not reproduced | errors |")
print("|---|---|---|---|---|---|---|")
for (k, world), r in sorted(rows.items()):
    print("| %s | %s | %d | %d | %d | %d | %d |" % (k, world, r["n"], r["plain"], r["named"], r["miss"], r["error"]))
print()
print("| K | world | world rule of the miss | count |")
print("|---|---|---|---|")
for ((k, world), rule), n in sorted(misses.items(), key=lambda x: (x[0][0], -x[1])):
    print("| %s | %s | %s | %d |" % (k, world, rule, n))
EOF
if [ -n "$rules" ]; then
  echo
  python3 "$here/replay_agreement.py" "$rules" --sweeps "$out" --physical "${PHYSICAL:-die:Alignment,die:Docking,die:Recover}"
fi
