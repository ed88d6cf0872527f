morphcheck_add_test(model_test
  SOURCES protocol_core_test.cpp disassembly_test.cpp new_robot_attached_test.cpp
  LIBS morphcheck::model
  LABELS model)

# Replays checker traces through robot facades: needs the checker and the
# trace builder, so it is its own executable.
morphcheck_add_test(facade_replay_test
  SOURCES facade_replay_test.cpp
  LIBS morphcheck::checker morphcheck::reports morphcheck::organisms
  LABELS model)
