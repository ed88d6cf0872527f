add_library(morphcheck_properties
  src/property.cpp
  src/evaluate.cpp
)
add_library(morphcheck::properties ALIAS morphcheck_properties)
target_include_directories(morphcheck_properties PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morphcheck_properties PUBLIC morphcheck::model PRIVATE morphcheck::options)
