# morphcheck_add_library(<folder> SOURCES <files...> [PUBLIC <targets...>] [PRIVATE <targets...>])
#   The library of one top-level folder: target morphcheck_<folder> with the
#   ALIAS morphcheck::<folder>, public headers in <folder>/include, private
#   ones in <folder>/src, and the project's warning and sanitizer options.
function(morphcheck_add_library folder)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(morphcheck_${folder} ${ARG_SOURCES})
  add_library(morphcheck::${folder} ALIAS morphcheck_${folder})
  target_include_directories(morphcheck_${folder}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(morphcheck_${folder} PUBLIC ${ARG_PUBLIC} PRIVATE morphcheck::options ${ARG_PRIVATE})
endfunction()
