# libFuzzer harnesses, opt-in: configure with clang and -DMORPHCHECK_FUZZ=ON
# (tests/fuzz/README.md). tests/fuzz/run.sh builds and runs them without
# CMake, for CI's short run.
option(MORPHCHECK_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
if(MORPHCHECK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MORPHCHECK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(reader IN ITEMS sequence shape_file trace trace_verify sweep_shard order trail map)
    add_executable(fuzz_${reader} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${reader}.cpp)
    target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${reader} PRIVATE morphcheck::organisms morphcheck::reports)
  endforeach()
  # The Promela trail and map readers (promela_instance.hpp).
  target_link_libraries(fuzz_trail PRIVATE morphcheck::promela)
  target_link_libraries(fuzz_map PRIVATE morphcheck::promela)
endif()
