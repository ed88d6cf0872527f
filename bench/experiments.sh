#!/usr/bin/env bash
# The paper's experiment (section 5, Figs. 10 and 12) on Box2D: organism 2
# and a snake, each by single and by multiple entries, over SEEDS seeds, 40
# robots, one cycle each. Writes every run's JSON report to OUT/ and prints a
# markdown table of completion times (from the seed's docking with the socket
# to the last robot informed, as the paper measures) with mean, spread and
# the single/multiple ratio; runs that do not finish within the time limit
# are counted, not dropped. docs/experiments.md explains the figures.
#
#   bench/experiments.sh [MORPHCHECK] [SEEDS] [OUT] [TIME_LIMIT_S] [VARIANT]
#   bench/experiments.sh build/release/cli/morphcheck 20 /tmp/experiments 10800
set -euo pipefail
BIN=${1:-build/release/cli/morphcheck}
SEEDS=${2:-20}
OUT=${3:-experiments-out}
LIMIT=${4:-10800}
VARIANT=${5:-paper}
# Other shapes (library names or sequences) by SHAPES="organism2 BBBBBB000000".
SHAPES=${SHAPES:-organism2 snake}
mkdir -p "$OUT"
for shape in $SHAPES; do
  for strategy in single multiple; do
    for seed in $(seq 1 "$SEEDS"); do
      f="$OUT/$shape-$strategy-$seed.json"
      "$BIN" simulate --shape "$shape" --strategy "$strategy" --robots 40 --seed "$seed" \
        --time-limit "$LIMIT" --variant "$VARIANT" --json > "$f"
    done
    echo "done: $shape $strategy ($SEEDS seeds)" >&2
  done
done
python3 - "$OUT" "$SEEDS" "$LIMIT" $SHAPES <<'PY'
import json, statistics, sys, glob, os
out, seeds, limit = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
shapes = sys.argv[4:]
def load(shape, strategy):
    runs = []
    for seed in range(1, seeds + 1):
        with open(os.path.join(out, f"{shape}-{strategy}-{seed}.json")) as f:
            j = json.load(f)
        assert j["format"] == "morphcheck-simulation" and j["version"] in (1, 2)  # 2 added `physical`
        runs.append(j)
    return runs
def minutes(s): return s / 60.0
print(f"| shape | strategy | finished | mean (min) | sd (min) | min .. max (min) | median (min) | mean dockings | mean expellings | mean recoveries |")
print("|---|---|---|---|---|---|---|---|---|---|")
means = {}
for shape in shapes:
    for strategy in ("single", "multiple"):
        runs = load(shape, strategy)
        done = [r["cycles"][0]["completion_s"] for r in runs if r["cycles"] and r["cycles"][0]["completion_s"] is not None]
        unfinished = [r["config"]["seed"] for r in runs if not (r["cycles"] and r["cycles"][0]["completion_s"] is not None)]
        if done:
            m = statistics.mean(done); means[(shape, strategy)] = m
            sd = statistics.stdev(done) if len(done) > 1 else 0.0
            row = f"{minutes(m):.1f} | {minutes(sd):.1f} | {minutes(min(done)):.1f} .. {minutes(max(done)):.1f} | {minutes(statistics.median(done)):.1f}"
        else:
            row = "- | - | - | -"
        tot = lambda k: statistics.mean(r["totals"][k] for r in runs)
        note = f"{len(done)}/{len(runs)}" + (f" (not finished: seeds {', '.join(map(str, unfinished))})" if unfinished else "")
        print(f"| {shape} | {strategy} | {note} | {row} | {tot('dockings'):.1f} | {tot('expellings'):.1f} | {tot('recoveries'):.1f} |")
print()
for shape in shapes:
    if (shape, "single") in means and (shape, "multiple") in means:
        print(f"- {shape}: single / multiple = {means[(shape,'single')] / means[(shape,'multiple')]:.2f}")
PY
