add_library(morphcheck_checker
  src/state_store.cpp
  src/bfs.cpp
  src/counterexample.cpp
  src/protocol_system.cpp
)
add_library(morphcheck::checker ALIAS morphcheck_checker)
target_include_directories(morphcheck_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morphcheck_checker
  PUBLIC morphcheck::model morphcheck::properties
  PRIVATE morphcheck::options PkgConfig::XXHASH Threads::Threads)
