# Benchmarks are built with the project but never run by ctest: they are
# long, and timing belongs in docs/performance.md, not in a test verdict.
add_executable(checker_bench checker_bench.cpp)
target_link_libraries(checker_bench PRIVATE morphcheck::checker morphcheck::organisms benchmark::benchmark morphcheck::options)
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE morphcheck::sim benchmark::benchmark morphcheck::options)
add_executable(chart_bench chart_bench.cpp)
target_link_libraries(chart_bench PRIVATE morphcheck::reports morphcheck::checker morphcheck::organisms benchmark::benchmark morphcheck::options)
