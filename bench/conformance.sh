#!/usr/bin/env bash
# Conformance over many simulated runs (docs/simulation.md, "Conformance"):
# `morphcheck simulate --conformance` on the library shapes and random shapes
# (random:6, every tree of 2 to 6 robots the strategy can grow; crossing7 has
# 7), both strategies, both variants, each fault, with the arena's full swarm
# of 40 robots, SEEDS seeds each, TIME_LIMIT simulated seconds per run. Every
# run is one JSON line in OUT (its command, the configuration, the report);
# bench/conformance_table.py aggregates them into the per-rule table, the
# list of missing steps and the physical monitors' violations. Not a test.
#
#   bench/conformance.sh [MORPHCHECK] [SEEDS] [TIME_LIMIT] [JOBS] [OUT]
set -euo pipefail
bin=${1:-build/release/cli/morphcheck}
seeds=${2:-4}
limit=${3:-300}
jobs=${4:-2}
out=${5:-conformance-runs.jsonl}
here=$(cd "$(dirname "$0")" && pwd)
shapes="organism1 organism2 cross snake H crossing7 snake5 z8 random:6"
faults="none ir-loss bus-loss stall dock-fail crosstalk death"

run_one() {
  local bin=$1 shape=$2 strategy=$3 variant=$4 faults=$5 seed=$6 limit=$7
  local cmd="morphcheck simulate --shape $shape --strategy $strategy --variant $variant --faults $faults --seed $seed --time-limit $limit --conformance"
  local json rc=0
  json=$(nice "$bin" simulate --shape "$shape" --strategy "$strategy" --variant "$variant" --faults "$faults" \
    --seed "$seed" --time-limit "$limit" --json --conformance 2> /dev/null) || rc=$?
  if [ "$rc" -eq 2 ] || [ -z "$json" ]; then
    jq -cn --arg cmd "$cmd" --argjson rc "$rc" '{command: $cmd, exit: $rc, error: true}'
    return 0
  fi
  jq -c --arg cmd "$cmd" --argjson rc "$rc" \
    '{command: $cmd, exit: $rc, config: .config, all_finished: .all_finished, simulated_s: .simulated_s, conformance: .conformance, physical: .physical}' <<< "$json"
}
export -f run_one

: > "$out"
for shape in $shapes; do
  for strategy in single multiple; do
    for variant in paper hardened; do
      for f in $faults; do
        for seed in $(seq 1 "$seeds"); do
          echo "$bin $shape $strategy $variant $f $seed $limit"
        done
      done
    done
  done
done | xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ >> "$out"
python3 "$here/conformance_table.py" "$out"
