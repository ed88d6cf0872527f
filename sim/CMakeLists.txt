# The physical world of the simulation (Box2D): bodies, drive, sensors, the IR
# channel, docking, motion skills, snapshots and animations. It sits beside
# the checker, above the protocol core, and holds no rule of the protocol.
morphcheck_add_library(sim
  SOURCES
    src/sim_def.cpp
    src/faces_pose.cpp
    src/robot_shape.cpp
    src/drive.cpp
    src/line_of_sight.cpp
    src/sensors.cpp
    src/ir_channel.cpp
    src/docking.cpp
    src/rule_faults.cpp
    src/random_faults.cpp
    src/trajectory_hash.cpp
    src/spatial_grid.cpp
    src/world.cpp
    src/body_overlap.cpp
    src/snapshot.cpp
    src/animation.cpp
    src/animation_script.cpp
    src/skills.cpp
    src/wanderer.cpp
    src/protocol_controller.cpp
    src/fault_rates.cpp
    src/experiment.cpp
    src/conformance_abstraction.cpp
    src/conformance_search.cpp
    src/conformance_monitor.cpp
    src/conformance_text.cpp
    src/replay_scene.cpp
    src/replay_faults.cpp
    src/physical_checks.cpp
    src/physical_monitor.cpp
    src/replay_monitors.cpp
    src/replay_explain.cpp
    src/replay.cpp
    src/replay_settings.cpp
  PUBLIC morphcheck::organisms morphcheck::model box2d::box2d fmt::fmt
  PRIVATE PkgConfig::XXHASH)
# Same seed, same trajectory: no fused multiply-adds that one build contracts
# and another does not.
target_compile_options(morphcheck_sim PRIVATE -ffp-contract=off)
