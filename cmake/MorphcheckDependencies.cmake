# Every third-party dependency comes from a Debian 12 package. A missing one
# stops the configure step with the package that provides it.
include(FindPackageHandleStandardArgs)

macro(morphcheck_require found_var what debian_package)
  if(NOT ${found_var})
    message(FATAL_ERROR
      "morphcheck needs ${what}, which was not found.\n"
      "On Debian 12: apt-get install ${debian_package}\n"
      "(or run scripts/setup.sh, which installs every dependency)")
  endif()
endmacro()

find_package(fmt QUIET CONFIG)
morphcheck_require(fmt_FOUND "fmt" "libfmt-dev")

find_package(CLI11 QUIET CONFIG)
morphcheck_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(nlohmann_json 3.10 QUIET CONFIG)
morphcheck_require(nlohmann_json_FOUND "nlohmann-json (>= 3.10)" "nlohmann-json3-dev")

find_package(Boost 1.74 QUIET COMPONENTS graph)
morphcheck_require(Boost_FOUND "Boost.Graph (>= 1.74)" "libboost-graph-dev")

find_package(PkgConfig QUIET)
morphcheck_require(PkgConfig_FOUND "pkg-config" "pkg-config")
pkg_check_modules(XXHASH QUIET IMPORTED_TARGET libxxhash)
morphcheck_require(XXHASH_FOUND "xxHash (pkg-config libxxhash)" "libxxhash-dev")
pkg_check_modules(Z3 QUIET IMPORTED_TARGET z3)
morphcheck_require(Z3_FOUND "Z3 (pkg-config z3)" "libz3-dev")
pkg_check_modules(NETTLE QUIET IMPORTED_TARGET nettle)
morphcheck_require(NETTLE_FOUND "Nettle (pkg-config nettle: SHA-256)" "nettle-dev")

find_package(box2d QUIET CONFIG)
morphcheck_require(box2d_FOUND "Box2D 2.4 (find_package(box2d))" "libbox2d-dev")

find_package(Threads REQUIRED)

if(MORPHCHECK_BUILD_TESTS)
  find_package(GTest QUIET CONFIG)
  morphcheck_require(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
endif()
if(MORPHCHECK_BUILD_BENCH)
  find_package(benchmark QUIET CONFIG)
  morphcheck_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()
