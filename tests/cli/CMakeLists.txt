morphcheck_add_test(cli_test
  SOURCES run_command.cpp shape_command_test.cpp shapes_command_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)

# Issue 10: hostile files, option values, limits and signals.
morphcheck_add_test(cli_hardening_test
  SOURCES run_command.cpp option_values_test.cpp output_files_test.cpp trace_reader_test.cpp input_files_test.cpp
          trace_verify_cli_test.cpp trace_shape_file_test.cpp merge_partition_test.cpp output_errors_test.cpp reports_input_test.cpp
          trace_svg_cli_test.cpp
  LIBS morphcheck::reports nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)
# Long checks stopped by limits and signals: a few seconds each (label slow).
morphcheck_add_test(cli_limits_test
  SOURCES limits_signals_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS cli slow)

# The libFuzzer harnesses (opt-in, clang only): tests/fuzz/README.md.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fuzz ${CMAKE_CURRENT_BINARY_DIR}/../fuzz)

morphcheck_add_test(liveness_cli_test
  SOURCES run_command.cpp liveness_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli liveness)

morphcheck_add_test(sweep_cli_test
  SOURCES run_command.cpp sweep_command_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt morphcheck::organisms
  LABELS cli sweep
  SLOW Sweep.MergedShardsEqualTheUnshardedRun)

# The CI gate: the sweep of issue 7 through the built binary (docs/ci.md).
morphcheck_add_test(gate_test
  SOURCES run_command.cpp gate_test.cpp
  LIBS fmt::fmt
  LABELS gate slow)

# Issue 8: the simulation from the command line.
morphcheck_add_test(simulate_cli_test SOURCES run_command.cpp simulate_command_test.cpp LIBS nlohmann_json::nlohmann_json fmt::fmt LABELS cli sim
  SLOW SimulateCommand.TheAnimationPlaysInAHeadlessBrowser)
target_include_directories(simulate_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# Issue 9: replaying counterexamples with the real controller in Box2D.
morphcheck_add_test(replay_cli_test SOURCES run_command.cpp replay_command_test.cpp LIBS nlohmann_json::nlohmann_json fmt::fmt LABELS cli sim)
# Issue 11: check --free-robots any, shape --synthesize-order, check --order.
morphcheck_add_test(any_k_order_cli_test
  SOURCES run_command.cpp any_k_order_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)
