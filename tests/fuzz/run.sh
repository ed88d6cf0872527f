#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (ASan + UBSan) and fuzzes each
# reader for a while. Not part of .ci/run (whose build uses g++): CI or a
# person runs it on its own.
#
#   tests/fuzz/run.sh              # 10 s per reader (30 s, plus about a minute to build)
#   tests/fuzz/run.sh 600          # a longer campaign: 10 min per reader
#   FUZZ_JOBS=2 tests/fuzz/run.sh  # parallel workers per reader
#   FUZZ_READERS="trail map" tests/fuzz/run.sh 600  # build and run only these
#
# Exits non-zero on the first crash, leak, hang (> 10 s) or sanitizer
# report; the input that caused it is left in build/fuzz/.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-10}
jobs=${FUZZ_JOBS:-1}
out=build/fuzz
mkdir -p "$out"
cxx=${CXX_FUZZ:-clang++}
if ! command -v "$cxx" >/dev/null; then
  echo "tests/fuzz/run.sh: $cxx not found (apt-get install clang)" >&2
  exit 77
fi
flags=(-std=c++20 -O2 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Iorganisms/include -Ireports/include -Ichecker/include -Imodel/include -Iproperties/include)
organisms=(organisms/src/sequence.cpp organisms/src/tree.cpp organisms/src/shape_file.cpp organisms/src/text_escape.cpp
           organisms/src/content_digest.cpp)
readers=${FUZZ_READERS:-sequence shape_file trace trace_verify sweep_shard order trail map}
wanted() { [[ " $readers " == *" $1 "* ]]; }
build() {  # name sources...: only the readers asked for
  local name=$1; shift
  wanted "$name" || return 0
  if [[ ! -x $out/fuzz_$name || -n $(find tests/fuzz "$@" $out -maxdepth 1 -newer "$out/fuzz_$name" \( -name '*.[ch]pp' -o -name '*.a' \) | head -1) ]]; then
    "$cxx" "${flags[@]}" "$@" ${libs:-} -lfmt -lnettle -o "$out/fuzz_$name"
  fi
}
build sequence tests/fuzz/fuzz_sequence.cpp "${organisms[@]}"
build shape_file tests/fuzz/fuzz_shape_file.cpp "${organisms[@]}"
build trace tests/fuzz/fuzz_trace.cpp reports/src/trace_json.cpp reports/src/trace_text.cpp organisms/src/text_escape.cpp \
  organisms/src/content_digest.cpp
# The verifier rebuilds the model: every organisms, model and property
# source, the shape library (embedded as CMake does it), and the checker's
# ProtocolSystem (no engine). A few minutes to build.
shapes=$(ls organisms/shapes/*.shape | tr '\n' ';')
if [[ ! -f $out/shape_library_data.cpp || -n $(find organisms/shapes -newer "$out/shape_library_data.cpp" | head -1) ]]; then
  cmake "-DOUTPUT=$out/shape_library_data.cpp" "-DSHAPES=${shapes%;}" -P organisms/cmake/embed_shapes.cmake
fi
flags+=(-Iorganisms/src)
# The model, compiled once into an archive for the harnesses that run it
# (organisms/src/assembly_order.cpp, the order synthesis, links Z3).
archive() {  # name sources...: $out/libNAME.a; a source is compiled again when it or a header is newer than its object
  local name=$1; shift
  local lib=$out/lib$name.a objs=() src obj
  mkdir -p "$out/obj_$name"
  for src in "$@"; do
    obj=$out/obj_$name/$(basename "${src%.cpp}").o
    if [[ ! -f $obj || $src -nt $obj || -n $(find organisms model reports properties checker promela -name '*.hpp' \
                                               -newer "$obj" | head -1) ]]; then
      "$cxx" "${flags[@]}" -c "$src" -o "$obj"
    fi
    objs+=("$obj")
  done
  rm -f "$lib" && ar rcs "$lib" "${objs[@]}"
}
# The checker's ProtocolSystem, and the liveness code whose sentences the
# verifier compares with (checker/src/liveness_fair.cpp and the graph it uses).
archive model organisms/src/*.cpp "$out/shape_library_data.cpp" model/src/*.cpp properties/src/*.cpp checker/src/protocol_system*.cpp \
  checker/src/{liveness_fair,graph,graph_scc,counterexample,state_store}.cpp
libs="$out/libmodel.a -lz3 -lxxhash" build trace_verify tests/fuzz/fuzz_trace_verify.cpp reports/src/trace_{json,text,step_writer,verify}.cpp
libs="$out/libmodel.a -lz3 -lxxhash" build order tests/fuzz/fuzz_order.cpp
# The sweep report names its cases and statuses as the checker's sweep does (checker/src/sweep.cpp, which runs cases).
wanted sweep_shard && archive checker checker/src/{bfs,liveness,liveness_metrics,sweep,symmetry}.cpp
libs="$out/libchecker.a $out/libmodel.a -lz3 -lxxhash" build sweep_shard tests/fuzz/fuzz_sweep_shard.cpp reports/src/sweep_{report,merge}.cpp
# The Promela readers: the export and the Z3 engine's rules (a rules map is
# checked against them), on the model.
flags+=(-Ipromela/include -Ipromela/src -Ichecker/src)
# (symbolic_check.cpp holds the symbolic view of a state, and brings the Z3 engine.)
{ wanted trail || wanted map; } && archive promela promela/src/*.cpp \
  checker/src/symbolic_{encoding,rules,check,counterexamples,invariant,seeds,strengthen}.cpp
{ wanted trail || wanted map; } && archive checker checker/src/{bfs,liveness,liveness_metrics,sweep,symmetry}.cpp
libs="$out/libpromela.a $out/libchecker.a $out/libmodel.a -lz3 -lxxhash" build trail tests/fuzz/fuzz_trail.cpp
libs="$out/libpromela.a $out/libchecker.a $out/libmodel.a -lz3 -lxxhash" build map tests/fuzz/fuzz_map.cpp

for name in $readers; do
  corpus=$out/corpus_$name
  mkdir -p "$corpus"
  echo "== fuzz_$name: ${seconds}s"
  # The seeds in the tree stay read-only; new inputs go to build/fuzz. The
  # verifier starts from the trace reader's seeds.
  seeds=../../tests/fuzz/seeds/${name%_verify}
  (cd "$out" && ./fuzz_$name -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -jobs="$jobs" -workers="$jobs" -print_final_stats=1 \
      "corpus_$name" "$seeds" 2>&1 | tail -n 20)
done
