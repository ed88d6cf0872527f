# The morphcheck executable: every cli/*.cpp. Each *_command.cpp is one
# subcommand that registers itself (commands.hpp), so a new command, or a
# helper beside it, is a new file here and nothing else.
file(GLOB MORPHCHECK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(morphcheck ${MORPHCHECK_CLI_SOURCES})
target_compile_definitions(morphcheck PRIVATE MORPHCHECK_VERSION="${PROJECT_VERSION}")
target_link_libraries(morphcheck PRIVATE
  morphcheck::organisms CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads morphcheck::options)
# The upper layers, once they exist as targets.
foreach(layer IN ITEMS model sim properties checker reports promela)
  if(TARGET morphcheck::${layer})
    target_link_libraries(morphcheck PRIVATE morphcheck::${layer})
  endif()
endforeach()
install(TARGETS morphcheck RUNTIME DESTINATION bin)
