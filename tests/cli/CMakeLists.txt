morphcheck_add_test(cli_test
  SOURCES run_command.cpp shape_command_test.cpp shapes_command_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  LABELS cli)
