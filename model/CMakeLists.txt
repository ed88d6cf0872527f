morphcheck_add_library(model
  SOURCES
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
  PUBLIC morphcheck::organisms fmt::fmt)
