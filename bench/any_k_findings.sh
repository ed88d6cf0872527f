#!/usr/bin/env bash
# Reruns the "Any K" section of docs/findings.md: organism 1 and 2 and every
# shape up to MAX_ROBOTS robots (default 5), both strategies, the paper and
# hardened variants, exclusive world, no faults, `check --free-robots any`
# (cap 2). Writes one morphcheck-check-any-k JSON document per line to OUT
# (default any_k.jsonl) and prints the tables.
#
#   bench/any_k_findings.sh [MORPHCHECK] [OUT] [MAX_STATES] [MAX_ROBOTS]
#
# Each run stops beyond MAX_STATES states (default 300000) per search and is
# then incomplete, never holds. Use a release build (cmake --preset release).
set -euo pipefail
bin=${1:-build/release/cli/morphcheck}
out=${2:-any_k.jsonl}
max_states=${3:-300000}
max_robots=${4:-5}
: > "$out"
run() {
  local shape=$1 variant=$2 strategy=$3
  "$bin" check "$shape" --free-robots any --variant "$variant" --strategy "$strategy" \
    --max-states "$max_states" --max-memory 4G -q --json | tr -d '\n' >> "$out" || true
  echo >> "$out"
}
# Every embeddable shape of 2..MAX_ROBOTS robots (the seed alone recruits nobody).
shapes=$("$bin" shapes -n "$max_robots" --list -q | awk -F'\t' 'NF == 5 && $1 ~ /^[BLR0]+$/ && $2 == 1 {print $1}')
for shape in organism1 organism2 $shapes; do
  for variant in paper hardened; do
    for strategy in single multiple; do
      run "$shape" "$variant" "$strategy"
    done
  done
done
python3 "$(dirname "$0")/any_k_table.py" "$out"
