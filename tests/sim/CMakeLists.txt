morphcheck_add_test(sim_test
  SOURCES
    sensor_geometry_test.cpp
    ir_channel_test.cpp
    docking_test.cpp
    scenario_test.cpp
    animation_test.cpp
    body_faults_test.cpp
    swarm_test.cpp
    alignment_skill_test.cpp
    random_faults_test.cpp
    protocol_scenario_test.cpp
    replay_settings_test.cpp
  LIBS morphcheck::sim
  LABELS sim
  # Headless Chromium, and a long protocol scenario.
  SLOW Animation.APageThatAHeadlessBrowserPlays Animation.MarksAreListedAndTickTheSlider
       Animation.ThePageSaysWhatTheRunCameToAndOpensThere
       ProtocolScenario.AnOverheardMsgUnDockedLetsAPaperRobotGoBeforeItsChild)
target_include_directories(sim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# The core change test: the checker and the simulation run one protocol core.
morphcheck_add_test(sim_core_change_test
  SOURCES core_change_test.cpp
  LIBS morphcheck::sim morphcheck::checker morphcheck::properties morphcheck::organisms
  LABELS sim checker)

# Conformance: the simulation checks the abstract model.
morphcheck_add_test(sim_conformance_test
  SOURCES conformance_test.cpp physical_monitor_test.cpp
  LIBS morphcheck::sim
  LABELS sim)
