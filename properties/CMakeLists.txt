morphcheck_add_library(properties
  SOURCES
    src/property.cpp
    src/evaluate.cpp
    src/by_construction.cpp
  PUBLIC morphcheck::model)
