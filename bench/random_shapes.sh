#!/usr/bin/env bash
# The paper's experiment as it runs in the paper: a shape drawn at random per
# cycle (`--shape random`, the library's shapes), CYCLES cycles a run with
# disassembly between them, seeds 1..SEEDS, both strategies, paper variant,
# 40 robots. Writes every run's JSON report to OUT/ and prints the markdown
# table of docs/experiments.md, "A random shape each cycle": per strategy the
# cycles finished, the completion times, the premature undockings and the
# disassembly times (from the order to disassemble to the last undocking), then per shape the mean completion under each strategy.
#
#   bench/random_shapes.sh [MORPHCHECK] [SEEDS] [CYCLES] [OUT] [TIME_LIMIT_S]
set -euo pipefail
BIN=${1:-build/release/cli/morphcheck}
SEEDS=${2:-5}
CYCLES=${3:-5}
OUT=${4:-random-shapes-out}
LIMIT=${5:-36000}
mkdir -p "$OUT"
for strategy in single multiple; do
  for seed in $(seq 1 "$SEEDS"); do
    "$BIN" simulate --shape random --strategy "$strategy" --robots 40 --seed "$seed" \
      --cycles "$CYCLES" --time-limit "$LIMIT" --json > "$OUT/$strategy-$seed.json"
  done
done
python3 - "$OUT" "$SEEDS" <<'PY'
import json, os, statistics, sys
out, seeds = sys.argv[1], int(sys.argv[2])
per_shape = {}
print("| strategy | cycles finished | mean completion (min) | median (min) | sd (min) | min .. max (min) | premature undockings | mean disassembly (s) |")
print("|---|---|---|---|---|---|---|---|")
for strategy in ("single", "multiple"):
    cycles, seed_of, started = [], {}, {}
    for seed in range(1, seeds + 1):
        with open(os.path.join(out, f"{strategy}-{seed}.json")) as f:
            j = json.load(f)
        assert j["format"] == "morphcheck-simulation" and j["version"] == 1
        for c in j["cycles"]:
            seed_of[id(c)] = seed
        for e in j["events"]:
            if e["event"] == "disassembly-started":
                started[(seed, e["cycle"])] = e["time_s"]
        cycles += j["cycles"]
    done = [c["completion_s"] / 60 for c in cycles if c["completion_s"] is not None]
    for c in cycles:
        if c["completion_s"] is not None:
            per_shape.setdefault(c["shape"], {}).setdefault(strategy, []).append(c["completion_s"] / 60)
    premature = sum(c["premature_undockings"] or 0 for c in cycles)
    dis = [c["disassembled_s"] - started[(seed_of[id(c)], c["cycle"])] for c in cycles
           if c["disassembled_s"] is not None and (seed_of[id(c)], c["cycle"]) in started]
    print(f"| {strategy} | {len(done)}/{len(cycles)} | {statistics.mean(done):.1f} | {statistics.median(done):.1f} | "
          f"{statistics.stdev(done):.1f} | {min(done):.1f} .. {max(done):.1f} | {premature} | "
          f"{statistics.mean(dis) if dis else float('nan'):.1f} |")
print()
print("| shape | cycles | single mean (min) | multiple mean (min) |")
print("|---|---|---|---|")
for shape in sorted(per_shape):
    s, m = per_shape[shape].get("single", []), per_shape[shape].get("multiple", [])
    fmt = lambda v: f"{statistics.mean(v):.1f}" if v else "-"
    print(f"| {shape} | {len(s)} / {len(m)} | {fmt(s)} | {fmt(m)} |")
PY
