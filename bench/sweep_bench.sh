#!/bin/sh
# The sweep benchmarks of docs/performance.md ("Current figures"). Not
# run by ctest. Usage: bench/sweep_bench.sh [BUILD_DIR] [JOBS]
# (default build/release, 2 jobs; MORPHCHECK_BENCH_EXPLORE_ALL=1 adds row 2
# with --explore-all, MORPHCHECK_BENCH_NO_SYMMETRY=1 with --no-symmetry,
# MORPHCHECK_BENCH_8=1 the whole of n = 8). Prints each sweep's summary table and its
# wall time, peak memory and shapes per second.
set -eu
build=${1:-build/release}
jobs=${2:-2}
bin="$build/cli/morphcheck"
[ -x "$bin" ] || { echo "no $bin: cmake --preset release && cmake --build --preset release" >&2; exit 2; }

run() {
  name=$1; shift
  echo "== $name"
  start=$(date +%s.%N)
  /usr/bin/time -f "peak RSS %M KiB, %U s user, %S s system" "$bin" sweep "$@" --jobs "$jobs" -q | sed -n '1,12p' || true
  end=$(date +%s.%N)
  echo "wall $(echo "$end - $start" | bc) s"
}

# 1. Up to 7 robots, both strategies, paper, K = 1, no faults, safety (target <= 10 s).
run "7 robots, paper, K=1, no faults, safety" --max-robots 7 --strategy single,multiple --variant paper -k 1
# 2. Up to 7 robots, both strategies, K = 2, IR loss, safety + always-assemblable (target <= 5 min).
run "7 robots, paper, K=2, ir-loss, safety + always-assemblable" --max-robots 7 --strategy single,multiple \
  --variant paper -k 2 --faults ir-loss --property all,always-assemblable
# 2'. The same with --explore-all (no early decisions: every case explored
# whole, edges kept to the end), for the before/after of docs/performance.md.
if [ "${MORPHCHECK_BENCH_EXPLORE_ALL:-0}" = 1 ]; then
  run "7 robots, as row 2, --explore-all" --max-robots 7 --strategy single,multiple \
    --variant paper -k 2 --faults ir-loss --property all,always-assemblable --explore-all
fi
# 2''. The same with --no-symmetry (self-mirror shapes counted state by state,
# not one state per mirror orbit), for the quotient's share.
if [ "${MORPHCHECK_BENCH_NO_SYMMETRY:-0}" = 1 ]; then
  run "7 robots, as row 2, --no-symmetry" --max-robots 7 --strategy single,multiple \
    --variant paper -k 2 --faults ir-loss --property all,always-assemblable --no-symmetry
fi
# 3. The stretch, estimated: every 200th shape of exactly 8 robots, as row 2
# (multiply the states and CPU seconds by 200 for the whole of n = 8).
sample=$(mktemp)
"$bin" shapes -n 8 --list -q | awk -F '\t' 'NR > 1 { s = $1; n = gsub(/[BLR]/, "", s); if (n == 7 && k++ % 200 == 0) print $1 }' > "$sample"
run "every 200th 8-robot shape ($(wc -l < "$sample") shapes), as row 2" --shapes "$sample" --strategy single,multiple \
  --variant paper -k 2 --faults ir-loss --property all,always-assemblable
rm -f "$sample"
if [ "${MORPHCHECK_BENCH_8:-0}" = 1 ]; then
  # 3. The stretch: up to 8 robots, as row 2.
  run "8 robots, paper, K=2, ir-loss, safety + always-assemblable" --max-robots 8 --strategy single,multiple \
    --variant paper -k 2 --faults ir-loss --property all,always-assemblable
fi
