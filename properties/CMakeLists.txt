morphcheck_add_library(properties
  SOURCES
    src/property.cpp
    src/evaluate.cpp
  PUBLIC morphcheck::model)
