morphcheck_add_library(promela
  SOURCES
    src/tabulate.cpp
    src/emit.cpp
    src/comment_text.cpp
    src/trail.cpp
    src/trail_walk.cpp
    src/rules_emit.cpp
    src/rules_trail.cpp
  PUBLIC morphcheck::reports
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
