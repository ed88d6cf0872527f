morphcheck_add_test(cli_test
  SOURCES run_command.cpp shape_command_test.cpp shapes_command_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)

# Issue 10: hostile files, option values, limits and signals.
morphcheck_add_test(cli_hardening_test
  SOURCES run_command.cpp option_values_test.cpp output_files_test.cpp input_files_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)
# Long checks stopped by limits and signals: a few seconds each.
morphcheck_add_test(cli_limits_test
  SOURCES limits_signals_test.cpp
  LABELS cli slow)

