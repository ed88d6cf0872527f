# The GoogleTest suite, run through ctest. Each folder is one area (one test
# executable per area, named after it); add a folder with add_subdirectory
# and declare its executables with morphcheck_add_test.
include(GoogleTest)

# morphcheck_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
#   Builds test executable <name> from SOURCES, linked with GTest::gtest_main,
#   gmock, morphcheck::options and LIBS, and registers each TEST with ctest
#   (gtest_discover_tests, so `ctest -R` selects single cases).
#   MORPHCHECK_BINARY is defined as the path of the built morphcheck
#   executable, for tests that run the command line.
function(morphcheck_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LIBS;LABELS")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "morphcheck_add_test(${name}): no SOURCES")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock morphcheck::options)
  target_compile_definitions(${name} PRIVATE MORPHCHECK_BINARY="$<TARGET_FILE:morphcheck>")
  add_dependencies(${name} morphcheck)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(organisms)
add_subdirectory(cli)
add_subdirectory(model)
add_subdirectory(checker)
add_subdirectory(reports)
add_subdirectory(sim)
add_subdirectory(promela)
