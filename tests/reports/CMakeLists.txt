# The trace verifier (reports/trace_verify.hpp) on traces built in-process:
# every counterexample the engines find verifies, edited ones do not.
morphcheck_add_test(reports_test
  SOURCES trace_verify_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS reports)
target_include_directories(reports_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../checker)
