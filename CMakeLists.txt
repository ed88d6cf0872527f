cmake_minimum_required(VERSION 3.25)
project(morphcheck VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Model checker for the recruitment protocols of self-assembling swarm robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MORPHCHECK_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MORPHCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MORPHCHECK_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(MORPHCHECK_BUILD_BENCH "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})

# Release builds (the ones benchmarks use) inline across libraries: the
# protocol core's small step functions sit on the checker's hot path.
include(CheckIPOSupported)
check_ipo_supported(RESULT MORPHCHECK_IPO_SUPPORTED OUTPUT _ipo_message LANGUAGES CXX)
if(MORPHCHECK_IPO_SUPPORTED)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MorphcheckDependencies)
include(MorphcheckCompileOptions)
include(MorphcheckLibrary)

# Layering, bottom to top; each library may use only those listed before it.
#   organisms -> model -> properties -> checker -> reports -> cli
add_subdirectory(organisms)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(properties)
add_subdirectory(checker)
add_subdirectory(reports)
add_subdirectory(promela)
add_subdirectory(cli)

if(MORPHCHECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MORPHCHECK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
