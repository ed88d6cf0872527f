add_library(morphcheck_organisms
  src/tree.cpp
  src/sequence.cpp
  src/node_lists.cpp
  src/grid.cpp
)
add_library(morphcheck::organisms ALIAS morphcheck_organisms)
target_include_directories(morphcheck_organisms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morphcheck_organisms PUBLIC fmt::fmt PRIVATE morphcheck::options)
