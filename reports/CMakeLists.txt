morphcheck_add_library(reports
  SOURCES
    src/check_report.cpp
    src/any_k_report.cpp
    src/trace_builder.cpp
    src/trace_step_writer.cpp
    src/trace_verify.cpp
    src/trace_shape_file.cpp
    src/trace_json.cpp
    src/trace_text.cpp
    src/chart_layout.cpp
    src/chart_svg.cpp
    src/liveness_report.cpp
    src/sweep_report.cpp
    src/sweep_merge.cpp
    src/junit_report.cpp
  PUBLIC morphcheck::checker
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
