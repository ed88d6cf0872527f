add_library(morphcheck_model
  src/protocol.cpp
  src/messages.cpp
  src/faults.cpp
  src/newcomer.cpp
  src/recruiter.cpp
  src/strategy.cpp
  src/site_state.cpp
  src/label.cpp
  src/state_codec.cpp
  src/abstract_model.cpp
  src/successors.cpp
  src/free_robot_steps.cpp
  src/face_steps.cpp
  src/describe.cpp
)
add_library(morphcheck::model ALIAS morphcheck_model)
target_include_directories(morphcheck_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(morphcheck_model PUBLIC morphcheck::organisms fmt::fmt PRIVATE morphcheck::options)
