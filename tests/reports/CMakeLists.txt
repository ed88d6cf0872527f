# The trace verifier (reports/trace_verify.hpp) on traces built in-process:
# every counterexample the engines find verifies, edited ones do not.
morphcheck_add_test(reports_test
  SOURCES trace_verify_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS reports)
target_include_directories(reports_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../checker)

# The message sequence chart (reports/trace_chart.hpp) read with libxml2,
# and drawn by headless chromium (skipped without it), read with libpng.
find_package(LibXml2 REQUIRED)
find_package(PNG REQUIRED)
morphcheck_add_test(trace_chart_test
  SOURCES trace_chart_test.cpp trace_chart_browser_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms LibXml2::LibXml2 PNG::PNG
  LABELS reports
  # Headless Chromium.
  SLOW TraceChartBrowser.*)
target_include_directories(trace_chart_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../checker ${CMAKE_CURRENT_SOURCE_DIR}/..)
