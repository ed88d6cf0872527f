#!/usr/bin/env bash
# Times the all-K engines on one shape (docs/z3-engine.md, "Current figures"):
# the time to an all-K verdict by each engine (Spacer: check --engine z3;
# the capped explicit model: check --free-robots any), the BMC time to
# depth 10, 20 and 40, and the explicit engine's time at K = 3, on the same
# question (hardened variant, multiple entries, exclusive world, no faults
# unless VARIANT/STRATEGY say otherwise). Prints one tab-separated line per
# question: shape, question, exit code, verdict summary, user+sys CPU
# seconds, wall seconds. A run still going after LIMIT seconds of wall time
# is stopped (SIGTERM, then SIGKILL 20 s later) and shows exit 124/137.
# On a loaded machine the CPU seconds are the figure to compare: a wall
# limit may stop a run that has had a small share of a core.
#
#   bench/any_k_z3_performance.sh MORPHCHECK SHAPE [LIMIT] [VARIANT] [STRATEGY] [DEPTHS] [ALL_K_LIMIT]
#
# ALL_K_LIMIT (default LIMIT) bounds the two all-K questions.
# Z3's own --time-limit is per property (per query for BMC), so the outer
# limit bounds the whole question. BMC runs at K = 2; a depth is skipped
# when a smaller one was not reached in LIMIT (BMC to D passes through
# every smaller depth), and the line says so. Runs at nice -n 10 (NICE=19 for 19).
# CPU_LIMIT=N bounds each question by N seconds of CPU (ulimit -t: the run
# is killed, exit 137 or 152) instead of LIMIT seconds of wall, and gives
# morphcheck's own --time-limit (wall) a day: on a loaded machine a CPU
# bound says "not within N CPU seconds", a wall bound says little.
set -uo pipefail
bin=$1
shape=$2
limit=${3:-600}
variant=${4:-hardened}
strategy=${5:-multiple}
depths=${6:-"10 20 40"}
all_k_limit=${7:-$limit}
common=(check "$shape" --variant "$variant" --strategy "$strategy" -q)
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT

measure() {
  local question=$1 limit=$2
  shift 2
  local start end code
  start=$(date +%s.%N)
  if [ -n "${CPU_LIMIT:-}" ]; then
    /usr/bin/time -f "%U %S" -o "$tmp.time" bash -c 'ulimit -t "$0"; exec "$@"' "$CPU_LIMIT" nice -n "${NICE:-10}" "$bin" "$@" > "$tmp" 2>&1
  else
    /usr/bin/time -f "%U %S" -o "$tmp.time" timeout -k 20 "$limit" nice -n "${NICE:-10}" "$bin" "$@" > "$tmp" 2>&1
  fi
  code=$?
  end=$(date +%s.%N)
  local cpu wall summary
  cpu=$(tail -n 1 "$tmp.time" 2>/dev/null | awk '{printf "%.1f", $1 + $2}')  # (time says "Command exited with non-zero status N" first)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f", b - a}')
  # The verdict lines, one word per property (holds, violated, no, incomplete, ...).
  summary=$(awk '/^  [a-z-]+ +(holds|violated|no violation|incomplete|inconclusive)/ {print $1 "=" $2}' "$tmp" | paste -sd, -)
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$shape" "$question" "$code" "${summary:-none}" "$cpu" "$wall"
  rm -f "$tmp.time"
  return $code
}

measure "z3 all-K (Houdini + Spacer)" "$all_k_limit" "${common[@]}" --engine z3 --time-limit "$all_k_limit"
measure "explicit all-K (--free-robots any)" "$all_k_limit" "${common[@]}" --free-robots any --time-limit "$all_k_limit" --max-memory 3G
bound="$limit s"
[ -n "${CPU_LIMIT:-}" ] && bound="$CPU_LIMIT s of CPU"
reached=1
for d in $depths; do
  if [ "$reached" = 0 ]; then
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$shape" "BMC K = 2 to depth $d" "-" "not run: a smaller depth was not reached in $bound" "-" "-"
    continue
  fi
  measure "BMC K = 2 to depth $d" "$limit" "${common[@]}" --engine z3 --free-robots 2 --depth "$d" --time-limit "$limit"
  code=$?
  [ "$code" -ge 124 ] && reached=0
  [ -n "${CPU_LIMIT:-}" ] && grep -q "incomplete" "$tmp" 2>/dev/null && reached=0
done
measure "explicit K = 3" "$limit" "${common[@]}" --free-robots 3 --time-limit "$limit" --max-memory 3G
