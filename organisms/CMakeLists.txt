# The shape library: organisms/shapes/*.shape, compiled in at build time.
file(GLOB MORPHCHECK_SHAPE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.shape)
set(MORPHCHECK_SHAPE_DATA ${CMAKE_CURRENT_BINARY_DIR}/shape_library_data.cpp)
add_custom_command(
  OUTPUT ${MORPHCHECK_SHAPE_DATA}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${MORPHCHECK_SHAPE_DATA} "-DSHAPES=${MORPHCHECK_SHAPE_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shapes.cmake
  DEPENDS ${MORPHCHECK_SHAPE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shapes.cmake
  COMMENT "Embedding the shape library"
  VERBATIM)

morphcheck_add_library(organisms
  SOURCES
    src/tree.cpp
    src/mirror.cpp
    src/sequence.cpp
    src/node_lists.cpp
    src/grid.cpp
    src/enumerate.cpp
    src/shape_analysis.cpp
    src/assembly_order.cpp
    src/shape_file.cpp
    src/content_digest.cpp
    src/text_escape.cpp
    src/shape_library.cpp
    src/resolve.cpp
    src/ascii_drawing.cpp
    src/svg_drawing.cpp
    ${MORPHCHECK_SHAPE_DATA}
  PUBLIC fmt::fmt
  PRIVATE PkgConfig::Z3 PkgConfig::NETTLE)
