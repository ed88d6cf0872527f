#!/usr/bin/env bash
# Reruns the matrix behind docs/findings.md: organism 1 and 2, both
# strategies, K = 1, 2, 3, each fault alone (`jostle` included) and all together, in both
# worlds, with the paper variant (and the hardened one under all faults).
# Writes one morphcheck-check JSON document per line to OUT (default
# findings.jsonl) and prints the table that docs/findings.md shows.
#
#   bench/findings.sh [MORPHCHECK] [OUT] [TIME_LIMIT_SECONDS]
#
# Use a release build (cmake --preset release); each check stops at the time
# limit (default 20 s) and then reports incomplete, never holds.
set -euo pipefail
bin=${1:-build/release/cli/morphcheck}
out=${2:-findings.jsonl}
limit=${3:-20}
all="ir-loss,bus-loss,stall,dock-fail,crosstalk,death,jostle"
: > "$out"
for shape in organism1 organism2; do
  for world in exclusive permissive; do
    for strategy in single multiple; do
      for k in 1 2 3; do
        for faults in none ir-loss bus-loss stall dock-fail crosstalk death jostle "$all"; do
          "$bin" check "$shape" --strategy "$strategy" -k "$k" --world "$world" --faults "$faults" \
            --time-limit "$limit" --max-memory 6G -q --json | tr -d '\n' >> "$out" || true
          echo >> "$out"
        done
        "$bin" check "$shape" --strategy "$strategy" -k "$k" --world "$world" --faults "$all" --variant hardened \
          --time-limit "$limit" --max-memory 6G -q --json | tr -d '\n' >> "$out" || true
        echo >> "$out"
      done
    done
  done
done
python3 "$(dirname "$0")/findings_table.py" "$out"
