#include "morphcheck/sim/sim_def.hpp"

namespace morphcheck::sim {

SimDef default_sim_def() {
  SimDef d;
  d.control_period_s = 0.100;      // Stage 2012: control step 100 ms
  // Ours: two 50 ms physics steps per control step. Robots move at most
  // 2.5 mm per step (1/32 of their size), which Box2D resolves without
  // tunnelling; 10 ms steps cost five times more and change nothing
  // measurable (docs/simulation.md, "Time").
  d.physics_substeps = 2;
  d.velocity_iterations = 8;       // Box2D's recommended values
  d.position_iterations = 3;

  d.arena_side_m = 8.0;            // paper section 5: 8 m x 8 m bounded arena
  d.wall_thickness_m = 0.1;        // ours: any thickness stops a robot
  d.robot_side_m = 0.08;           // paper section 2: 8 cm x 8 cm x 8 cm
  d.robot_mass_kg = 0.5;           // ours: only ratios matter (no robot pushes another far)
  d.socket_side_m = 0.08;          // the socket occupies one grid cell (docs/shapes.md)

  d.wheel_base_m = 0.07;           // ours: wheels just inside the 8 cm body
  d.max_wheel_speed_mps = 0.05;    // ours: twice the wandering speed
  d.wander_speed_mps = 0.025;      // Stage 2012: wandering about 2.5 cm/s
  d.align_speed_mps = 0.019;       // Stage 2012: aligning about 1.9 cm/s
  d.floor_friction = 0.6;          // ours: rubber on a lab floor

  // Proximity: paper Table 1 gives 8 sensors and 15 cm; Stage 2012
  // calibrated 11.5 cm and a 40 degree field. Two sensors per face, either
  // side of the docking unit (paper Fig. 2b); the lateral offset is ours.
  d.proximity = SensorDef{8, 0.115, 40.0, 0.02, 0.003};
  // Beacon detectors: paper Table 1, 8 detectors, 25 cm; Stage 2012: 180
  // degrees. The same photodiodes as the proximity sensors (paper section 2).
  d.beacon = SensorDef{8, 0.25, 180.0, 0.02, 0.02};
  // IR communication: paper Table 1, 4 channels, 150 cm; Stage 2012: 120
  // degrees, so adjacent channels overlap by 30 degrees and a message is heard
  // on one or two of them (paper section 2). Noise: none on the bearing, the
  // channel set is the reading.
  d.ir_comm = SensorDef{4, 1.5, 120.0, 0.0, 0.0};
  d.beacon_emission_deg = 120.0;   // ours: the LEDs either side of the docking unit
  d.ir_emission_deg = 120.0;       // ours: the same LED type as the receivers' field

  d.connector_offset_m = 0.045;    // Stage 2012: docking connectors 4.5 cm from the centre
  d.dock_lateral_tolerance_m = 0.01;   // ours: "the docking units can handle misalignment" (paper s. 2)
  d.dock_angle_tolerance_deg = 10.0;   // ours, same source
  d.dock_gap_tolerance_m = 0.015;      // ours: connectors (0.5 cm proud) within 1 cm of engaging
  // Ours: a lock starts closing on a robot this close (and within twice the
  // lateral and angle tolerances), which keeps creeping in while it closes;
  // the lock holds only if the robot is within tolerance when it has closed.
  d.dock_capture_gap_m = 0.03;
  d.docking_steps = 20;            // Stage 2012: docking 20 steps
  d.undocking_steps = 30;          // Stage 2012: undocking 30 steps

  d.recruitment_period_steps = 10; // Stage 2012: MSG-Recruitment every 10 steps on each recruiting face
  d.inrange_silence_steps = 150;   // Stage 2012: 150 steps of silence after MSG-InRange
  return d;
}

}  // namespace morphcheck::sim
