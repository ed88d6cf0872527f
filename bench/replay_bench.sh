#!/usr/bin/env bash
# The replay's benchmark (issue 9: a trace of up to 30 steps replayed in at
# most 2 s of wall time). Writes the 30-step lasso of docs/findings.md F10
# (B0, K = 2, ir-loss:docking-ready, eventually-assembled under strong
# fairness) and the other long traces of the findings, then times
# `morphcheck replay` on each, several seeds. Not a test: the figures go
# into docs/performance.md.
#
#   bench/replay_bench.sh [MORPHCHECK] [RUNS]
set -euo pipefail
bin=${1:-build/release/cli/morphcheck}
runs=${2:-5}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin" check B0 --strategy single -k 2 --faults ir-loss:docking-ready --property eventually-assembled \
  --fairness strong --trace "$dir/lasso30.json" -q > /dev/null || true
"$bin" check BBLL0000L0 --strategy multiple -k 2 --world permissive --property no-overlap \
  --trace "$dir/overlap26.json" -q > /dev/null || true
"$bin" check RBRR0000 --strategy single --property no-deadlock --trace "$dir/closed22.json" -q > /dev/null || true
for t in lasso30 overlap26 closed22; do
  steps=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["steps"]))' "$dir/$t.json")
  for seed in $(seq 1 "$runs"); do
    start=$(date +%s.%N)
    "$bin" replay "$dir/$t.json" --seed "$seed" --json > "$dir/out.json" || true
    end=$(date +%s.%N)
    python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print("%s (%s steps) seed %s: %.3f s wall, %.1f s simulated, %s" % (sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[6])-float(sys.argv[5]), r["simulated_s"], r["outcome"]))' \
      "$dir/out.json" "$t" "$steps" "$seed" "$start" "$end"
  done
done
