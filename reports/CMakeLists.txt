add_library(morphcheck_reports
  src/check_report.cpp
  src/trace_builder.cpp
  src/trace_json.cpp
  src/trace_text.cpp
)
add_library(morphcheck::reports ALIAS morphcheck_reports)
target_include_directories(morphcheck_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morphcheck_reports
  PUBLIC morphcheck::checker
  PRIVATE morphcheck::options nlohmann_json::nlohmann_json fmt::fmt)
