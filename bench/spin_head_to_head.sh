#!/usr/bin/env bash
# SPIN head-to-head (docs/performance.md, "SPIN head-to-head"): runs
# `morphcheck check` and SPIN's full search on `morphcheck export --promela`
# of the same instances and writes one Markdown table: states, transitions,
# seconds (wall and CPU), states/s, memory for both, and the ratios.
#
#   bench/spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S] [rules|tables]
#
# rules (the default): the export from the Z3 engine's transition system
# (docs/promela.md, "From the rules"): SPIN explores it on its own, so the
# instances are the ones the engines differ on (organism 1 and 2, both
# strategies, K = 2 and 3, IR loss). tables: the earlier export tabulated
# from our own search (small instances only: its pan grows with the state
# graph). SPIN_INSTANCES=bench: instead of those, the instances of
# bench/checker_bench.cpp (organism 2, both worlds), exported from the rules.
# Every instance with K >= 2 has the fault `jostle`: they stay the instances
# docs/performance.md measured when the knock-out was a default rule.
#
# MORPHCHECK should be the release build (build/release/cli/morphcheck),
# run at -j 2. SPIN runs with its best settings for a one-process safety
# search: -DSAFETY -DNOCLAIM -DCOLLAPSE (state compression; exact, unlike
# -DHC4), -O2, a hash table sized for the instance (-w), -m large enough
# for the depth-first stack, -DMEMLIM, partial-order reduction on (the
# default; the export is one process, so it has nothing to reduce).
# SPIN_NCORE=2 adds -DNCORE=2 (multi-core pan); SPIN_COMPRESSION=HC4 replaces
# -DCOLLAPSE by -DHC4 (hash compaction: 4 words a state, not exact). Everything runs at nice 10
# (the machine is shared); CPU seconds and maximum RSS come from
# /usr/bin/time, SPIN's rate from pan's own report. A SPIN search that
# outlives SPIN_TIME_LIMIT_S (default 1800) is stopped and its rate on the
# prefix is reported.
set -euo pipefail
MC=${1:?usage: spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S] [rules|tables]}
OUT=${2:?usage: spin_head_to_head.sh MORPHCHECK OUTDIR [SPIN_TIME_LIMIT_S] [rules|tables]}
LIMIT=${3:-1800}
FROM=${4:-rules}
NCORE=${SPIN_NCORE:-1}
COMPRESSION=${SPIN_COMPRESSION:-COLLAPSE}
MEMLIM=${SPIN_MEMLIM:-6000}
mkdir -p "$OUT"
TABLE="$OUT/spin_head_to_head_$FROM${SPIN_INSTANCES:+_$SPIN_INSTANCES}${SPIN_NCORE:+_ncore$SPIN_NCORE}${SPIN_COMPRESSION:+_$SPIN_COMPRESSION}.md"
NICE="nice -n 10"

# name | shape and options (as for check and export) | pan's -w
if [ "${SPIN_INSTANCES:-}" = bench ]; then
  INSTANCES=(
    "organism 2, single, K = 3, IR loss, permissive|organism2 --strategy single -k 3 --faults ir-loss,jostle --docking-give-up off --world permissive|22"
    "organism 2, multiple, K = 3, IR loss, permissive|organism2 --strategy multiple -k 3 --faults ir-loss,jostle --docking-give-up off --world permissive|26"
    "organism 2, multiple, K = 2, permissive|organism2 --strategy multiple -k 2 --world permissive --faults jostle|22"
    "organism 2, single, K = 3, IR loss|organism2 --strategy single -k 3 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 2, multiple, K = 2|organism2 --strategy multiple -k 2 --faults jostle|24"
  )
elif [ "$FROM" = rules ]; then
  INSTANCES=(
    "organism 1, single, K = 2, IR loss|organism1 --strategy single -k 2 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 1, multiple, K = 2, IR loss|organism1 --strategy multiple -k 2 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 1, single, K = 3, IR loss|organism1 --strategy single -k 3 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 1, multiple, K = 3, IR loss|organism1 --strategy multiple -k 3 --faults ir-loss,jostle --docking-give-up off|24"
    "organism 2, single, K = 2, IR loss|organism2 --strategy single -k 2 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 2, multiple, K = 2, IR loss|organism2 --strategy multiple -k 2 --faults ir-loss,jostle --docking-give-up off|24"
    "organism 2, single, K = 3, IR loss|organism2 --strategy single -k 3 --faults ir-loss,jostle --docking-give-up off|22"
    "organism 2, multiple, K = 3, IR loss|organism2 --strategy multiple -k 3 --faults ir-loss,jostle --docking-give-up off|26"
  )
else
  INSTANCES=(
    "B0, multiple, K = 1|B0 --strategy multiple -k 1|20"
    "organism 1, single, K = 1|organism1 --strategy single -k 1|20"
    "organism 1, multiple, K = 1|organism1 --strategy multiple -k 1|20"
    "BB00, multiple, K = 2|BB00 --strategy multiple -k 2|20"
    "BLR000, single, K = 2|BLR000 --strategy single -k 2|20"
  )
fi
if [ -n "${SPIN_ONLY:-}" ]; then  # a subset: SPIN_ONLY='organism 2, multiple, K = 3, IR loss'
  keep=()
  for row in "${INSTANCES[@]}"; do [[ "${row%%|*}" == $SPIN_ONLY ]] && keep+=("$row"); done
  INSTANCES=("${keep[@]}")
fi

{
  echo "| instance | tool | states | transitions | wall s | CPU s | states/s | memory | notes |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$TABLE"

timed() {  # timed FILE CMD...: runs CMD at nice 10, appends "wall user sys maxrss_kB" to FILE
  local f=$1; shift
  /usr/bin/time -f "%e %U %S %M" -o "$f" $NICE "$@"
}

for row in "${INSTANCES[@]}"; do
  IFS='|' read -r name args w <<< "$row"
  dir="$OUT/$FROM-$(echo "$name" | tr -c 'A-Za-z0-9' '_')"
  mkdir -p "$dir"
  # morphcheck: one search, two threads, no limit.
  # shellcheck disable=SC2086
  timed "$dir/check.time" "$MC" check $args -j 2 -q --json > "$dir/check.json" || true
  read -r c_states c_trans c_secs c_bps < <(python3 - "$dir/check.json" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
s = d["stats"]
print(s["states"], s["transitions"], s["seconds"], s["bytes_per_state"])
EOF
)
  read -r c_wall c_user c_sys c_rss < <(tail -1 "$dir/check.time")
  c_cpu=$(python3 -c "print(f'{$c_user+$c_sys:.2f}')")
  c_rate=$(python3 -c "print(f'{$c_states/max($c_secs,1e-9):.3g}')")
  echo "| $name | morphcheck | $c_states | $c_trans | $c_secs | $c_cpu | $c_rate | $((c_rss / 1024)) MB RSS, $c_bps B/state (visited set) | -j 2 |" >> "$TABLE"

  # SPIN: export (timed apart), generate, compile, search.
  # shellcheck disable=SC2086
  if ! timed "$dir/export.time" "$MC" export $args --from "$FROM" --promela "$dir/model.pml" --max-states 50000000 > "$dir/export.txt" 2>&1; then
    echo "| $name | SPIN | | | | | | | export refused: $(tail -1 "$dir/export.txt") |" >> "$TABLE"
    continue
  fi
  flags="-DSAFETY -DNOCLAIM -D$COMPRESSION -DMEMLIM=$MEMLIM"
  [ "$NCORE" -gt 1 ] && flags="$flags -DNCORE=$NCORE"
  (cd "$dir" && spin -a model.pml > spin_a.txt)
  (cd "$dir" && timed cc.time cc -O2 -w $flags -o pan pan.c)
  set +e
  (cd "$dir" && timed pan.time timeout "$LIMIT" ./pan -m10000000 -w"$w" -c0 -n > pan.txt 2>&1)
  status=$(cd "$dir" && grep -c "Command exited with non-zero status 124" pan.time || true)
  set -e
  read -r s_states s_trans s_secs s_rate s_mem < <(python3 - "$dir/pan.txt" <<'EOF'
import re, sys
t = open(sys.argv[1]).read()
def grab(p, default="0"):
    m = re.findall(p, t)
    return m[-1] if m else default
stored = grab(r"([0-9.e+]+) states, stored")
if stored == "0":  # stopped by the time limit: the last progress line ("Depth= ... States= 1e+06 ...")
    stored = grab(r"States=\s*([0-9.e+]+)")
    trans = grab(r"Transitions=\s*([0-9.e+]+)")
    secs = grab(r"Time=\s*([0-9.e+]+)")
    rate = float(stored) / float(secs) if float(secs) > 0 else 0
else:
    trans = grab(r"([0-9.e+]+) transitions \(= stored\+matched\)")  # pan prints 1.9872255e+08 for large counts
    secs = grab(r"(?:pan|cpu0): elapsed time ([0-9.e+]+) seconds")  # cpu0: with -DNCORE
    rate = float(grab(r"(?:pan|cpu0): rate\s+([0-9.e+]+) states/second"))
mem = grab(r"([0-9.]+)\s+total actual memory usage")
print(float(stored), float(trans), float(secs), rate, float(mem))
EOF
)
  read -r _ p_user p_sys p_rss < <(tail -1 "$dir/pan.time")
  read -r _ e_user e_sys _ < <(tail -1 "$dir/export.time")
  read -r cc_wall cc_user cc_sys _ < <(tail -1 "$dir/cc.time")
  s_cpu=$(python3 -c "print(f'{$p_user+$p_sys:.2f}')")
  cmds=$(grep -o '[0-9]* guarded commands' "$dir/export.txt" || true)
  note="export $(python3 -c "print(f'{$e_user+$e_sys:.1f}')") CPU s, cc -O2 $(python3 -c "print(f'{$cc_user+$cc_sys:.0f}')") CPU s, $cmds, -w$w"
  [ "$NCORE" -gt 1 ] && note="$note, NCORE=$NCORE"
  [ "$COMPRESSION" != COLLAPSE ] && note="$note, -D$COMPRESSION"
  if [ "$status" != 0 ]; then note="$note; stopped after $LIMIT s (rate on the prefix)"; fi
  # pan stops by itself at -DMEMLIM: "Warning: Search not completed" (the counts are the prefix's).
  if [ "$status" = 0 ] && grep -q "Search not completed" "$dir/pan.txt"; then
    status=memory; note="$note; stopped at -DMEMLIM=$MEMLIM MB, search not completed (rate on the prefix)"
  fi
  if grep -q "error: max search depth too small" "$dir/pan.txt"; then note="$note; depth limit hit"; fi
  echo "| $name | SPIN | $(printf '%.0f' "$s_states") | $(printf '%.0f' "$s_trans") | $s_secs | $s_cpu | $(printf '%.3g' "$s_rate") | $((p_rss / 1024)) MB RSS, pan: $s_mem MB | $note |" >> "$TABLE"
  ratio=$(python3 -c "
c_rate = $c_states / max($c_secs, 1e-9)
s_rate = $s_rate
cpu = f'CPU s SPIN/morphcheck {$s_cpu / max($c_cpu, 1e-9):.3g}x' if '$status' == '0' else 'SPIN did not finish'
speed = f'states/s morphcheck/SPIN {c_rate / s_rate:.3g}x' if s_rate else 'SPIN below its time resolution'
print(f'{speed}, {cpu}, RSS SPIN/morphcheck {$p_rss / max($c_rss, 1):.3g}x')")
  echo "| $name | ratio | | | | | | | $ratio |" >> "$TABLE"
done
cat "$TABLE"
