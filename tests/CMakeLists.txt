# The GoogleTest suite, run through ctest. Each folder is one area (one test
# executable per area, named after it); add a folder with add_subdirectory
# and declare its executables with morphcheck_add_test.
include(GoogleTest)

# morphcheck_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>]
#                     [SLOW <gtest patterns...>])
#   Builds test executable <name> from SOURCES, linked with GTest::gtest_main,
#   gmock, morphcheck::options and LIBS, and registers each TEST with ctest
#   (gtest_discover_tests, so `ctest -R` selects single cases), every one
#   with LABELS. The cases matching a SLOW pattern (GoogleTest filter syntax,
#   e.g. Faults.HardenedHolds*) also get the label `slow`, which the quick
#   preset leaves out (docs/ci.md, "Tests"); LABELS slow marks them all.
#   MORPHCHECK_BINARY is defined as the path of the built morphcheck
#   executable, for tests that run the command line.
function(morphcheck_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LIBS;LABELS;SLOW")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "morphcheck_add_test(${name}): no SOURCES")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock morphcheck::options)
  target_compile_definitions(${name} PRIVATE MORPHCHECK_BINARY="$<TARGET_FILE:morphcheck>")
  add_dependencies(${name} morphcheck)
  # gtest_discover_tests passes PROPERTIES through a list, which splits a
  # list of labels into separate properties; the labels are therefore set by
  # a script ctest includes after the discovered tests, on the lists of names
  # that each discovery writes (TEST_LIST).
  set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  set(script "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
  if(ARG_SLOW)
    list(JOIN ARG_SLOW ":" slow_filter)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow_filter}" TEST_LIST ${name}_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_filter}" TEST_LIST ${name}_SLOW_TESTS)
    string(APPEND script "foreach(t IN LISTS ${name}_SLOW_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${ARG_LABELS};slow\")\nendforeach()\n")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  endif()
  file(WRITE "${labels_script}" "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
endfunction()

add_subdirectory(organisms)
add_subdirectory(cli)
add_subdirectory(model)
add_subdirectory(checker)
add_subdirectory(reports)
add_subdirectory(sim)
add_subdirectory(promela)
