morphcheck_add_library(checker
  SOURCES
    src/state_store.cpp
    src/bfs.cpp
    src/counterexample.cpp
    src/protocol_system.cpp
  PUBLIC morphcheck::model morphcheck::properties
  PRIVATE PkgConfig::XXHASH Threads::Threads)
