#!/usr/bin/env bash
# SPIN head-to-head (docs/performance.md, "SPIN head-to-head"): runs
# `morphcheck check` and SPIN's full search on `morphcheck export --promela`
# of the same instances and writes one Markdown table: states, transitions,
# seconds, states/s, bytes/state for both, and the ratios.
#
#   bench/spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S]
#
# MORPHCHECK should be the release build (build/release/cli/morphcheck).
# SPIN runs with its best settings for a single-process safety search:
# -DSAFETY -DNOCLAIM -DCOLLAPSE (state compression; exact, unlike -DHC4),
# -DNCORE=2 (both cores), -O2, a 2^24-slot hash table, -m large enough for
# the depth-first stack (10^6 steps: the deepest of these instances is a few hundred), partial-order reduction on (the default; the
# export is one process, so it has nothing to reduce). Bytes per state for
# SPIN: "total actual memory usage" over "states, stored" (the hash table
# included, as morphcheck's visited-set figure includes its table).
# A SPIN search that outlives SPIN_TIME_LIMIT_S (default 1800) is stopped
# and its rate on the prefix is reported.
set -euo pipefail
MC=${1:?usage: spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S]}
OUT=${2:?usage: spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S]}
LIMIT=${3:-1800}
mkdir -p "$OUT"
TABLE="$OUT/spin_head_to_head.md"

# name | shape and options (as for check and export)
INSTANCES=(
  "B0, multiple, K = 1|B0 --strategy multiple -k 1"
  "organism 1, single, K = 1|organism1 --strategy single -k 1"
  "organism 1, multiple, K = 1|organism1 --strategy multiple -k 1"
  "BB00, multiple, K = 2|BB00 --strategy multiple -k 2"
  "BLR000, single, K = 2|BLR000 --strategy single -k 2"
)
# Larger instances (organism 2 at K = 1: 7,305 commands; organism 2 at
# K = 2: 7.75 M states) are beyond what the export is for: see docs/promela.md.

{
  echo "| instance | tool | states | transitions | seconds | states/s | bytes/state | notes |"
  echo "|---|---|---|---|---|---|---|---|"
} > "$TABLE"

for row in "${INSTANCES[@]}"; do
  name=${row%%|*}
  args=${row#*|}
  dir="$OUT/$(echo "$name" | tr -c 'A-Za-z0-9' '_')"
  mkdir -p "$dir"
  # morphcheck: one search, two threads, no limit.
  # shellcheck disable=SC2086
  "$MC" check $args -j 2 -q --json > "$dir/check.json" || true
  read -r c_states c_trans c_secs c_bps < <(python3 - "$dir/check.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
s = d["stats"]
print(s["states"], s["transitions"], s["seconds"], s["bytes_per_state"])
EOF
)
  c_rate=$(python3 -c "print(f'{$c_states/max($c_secs,1e-9):.3g}')")
  echo "| $name | morphcheck | $c_states | $c_trans | $c_secs | $c_rate | $c_bps | -j 2 |" >> "$TABLE"

  # SPIN: export (timed apart), generate, compile, search.
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  if ! "$MC" export $args --promela "$dir/model.pml" --max-states 50000000 > "$dir/export.txt" 2>&1; then
    echo "| $name | SPIN | | | | | | export refused: $(tail -1 "$dir/export.txt") |" >> "$TABLE"
    continue
  fi
  t1=$(date +%s.%N)
  (cd "$dir" && spin -a model.pml > spin_a.txt && cc -O2 -w -DSAFETY -DNOCLAIM -DCOLLAPSE -DNCORE=2 -DMEMLIM=16000 -o pan pan.c)
  t2=$(date +%s.%N)
  set +e
  (cd "$dir" && timeout "$LIMIT" ./pan -m1000000 -w24 -c0 -n > pan.txt 2>&1)
  status=$?
  set -e
  read -r s_states s_trans s_secs s_mem < <(python3 - "$dir/pan.txt" <<'EOF'
import re, sys
t = open(sys.argv[1]).read()
def grab(p, default="0"):
    m = re.findall(p, t)
    return m[-1] if m else default
stored = grab(r"(\d+) states, stored")
if stored == "0":  # stopped by the time limit: the last progress line ("Depth= ... States= 1e+06 ...")
    stored = grab(r"States=\s*([0-9.e+]+)")
    trans = grab(r"Transitions=\s*([0-9.e+]+)")
    secs = grab(r"Time=\s*([0-9.e+]+)")
else:
    trans = grab(r"(\d+) transitions \(= stored\+matched\)")
    secs = grab(r"pan: elapsed time ([0-9.e+]+) seconds")
mem = grab(r"([0-9.]+)\s+total actual memory usage")
print(float(stored), float(trans), float(secs), float(mem))
EOF
)
  note="export $(python3 -c "print(f'{$t1-$t0:.1f}')") s, cc $(python3 -c "print(f'{$t2-$t1:.1f}')") s, $(grep -o '[0-9]* guarded commands' "$dir/export.txt")"
  if [ "$status" = 124 ]; then note="$note; stopped after $LIMIT s (rate on the prefix)"; fi
  # pan prints whole hundredths of a second: a 0 is below its resolution, no rate.
  s_rate=$(python3 -c "print(f'{$s_states/$s_secs:.3g}' if $s_secs > 0 else '-')")
  s_bps=$(python3 -c "print(f'{$s_mem*1048576/max($s_states,1):.1f}')")
  echo "| $name | SPIN | $(printf '%.0f' "$s_states") | $(printf '%.0f' "$s_trans") | $s_secs | $s_rate | $s_bps | $note |" >> "$TABLE"
  ratio=$(python3 -c "
c_rate = $c_states / max($c_secs, 1e-9)
s_rate = $s_states / $s_secs if $s_secs > 0 else None
speed = f'states/s morphcheck/SPIN {c_rate / s_rate:.2g}x' if s_rate else 'SPIN below its time resolution'
print(f'{speed}, bytes/state SPIN/morphcheck {$s_bps / max($c_bps, 1e-9):.2g}x')")
  echo "| $name | ratio | | | | | | $ratio |" >> "$TABLE"
done
cat "$TABLE"
