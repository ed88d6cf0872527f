morphcheck_add_library(checker
  SOURCES
    src/state_store.cpp
    src/bfs.cpp
    src/counterexample.cpp
    src/protocol_system.cpp
    src/protocol_system_liveness.cpp
    src/graph.cpp
    src/graph_scc.cpp
    src/liveness.cpp
    src/liveness_fair.cpp
    src/liveness_metrics.cpp
    src/sweep.cpp
    src/symbolic_encoding.cpp
    src/symbolic_rules.cpp
    src/symbolic_check.cpp
    src/symbolic_counterexamples.cpp
    src/symbolic_invariant.cpp
    src/symbolic_seeds.cpp
    src/symbolic_strengthen.cpp
    src/any_k.cpp
    src/combined_check.cpp
    src/symmetry.cpp
  PUBLIC morphcheck::model morphcheck::properties
  PRIVATE PkgConfig::XXHASH PkgConfig::Z3 Threads::Threads Boost::graph fmt::fmt)
