#pragma once
// Every physical and timing constant of the simulation, in SI units, in one
// plain struct. default_sim_def() gives the calibration defaults; each is
// commented with where it comes from. "Stage 2012" is the authors' own Stage
// controller (the calibration table of issue 8); "paper" is Liu and Winfield,
// /work/shared/paper/liu-winfield-morphogenesis.txt.
#include <cstdint>

namespace morphcheck::sim {

/// One kind of IR sensor: how many a robot has, how far and how wide it sees.
struct SensorDef {
  int count = 0;               // per robot
  double range_m = 0.0;        // maximum detection distance
  double field_deg = 0.0;      // full opening angle, centred on the sensor's axis
  double lateral_m = 0.0;      // offset of the sensor from the face centre, along the face
  double noise_sd = 0.0;       // standard deviation of the reading's noise (see docs/simulation.md)
};

struct SimDef {
  // --- time ---
  double control_period_s = 0.0;   // controller call period
  int physics_substeps = 0;        // Box2D steps per control period
  int velocity_iterations = 0;     // Box2D solver iterations
  int position_iterations = 0;

  // --- arena and bodies ---
  double arena_side_m = 0.0;       // square arena, walls on all four sides
  double wall_thickness_m = 0.0;
  double robot_side_m = 0.0;       // robots are square boxes
  double robot_mass_kg = 0.0;
  double socket_side_m = 0.0;      // the "power socket" box

  // --- drive ---
  double wheel_base_m = 0.0;       // distance between the two wheels
  double max_wheel_speed_mps = 0.0;
  double wander_speed_mps = 0.0;   // Flocking
  double align_speed_mps = 0.0;    // Alignment and Docking approach
  double floor_friction = 0.0;     // wheel-floor friction coefficient (traction limit)

  // --- sensors ---
  SensorDef proximity;
  SensorDef beacon;
  SensorDef ir_comm;
  double beacon_emission_deg = 0.0;  // full angle of a face's beacon LEDs
  double ir_emission_deg = 0.0;      // full angle of a face's IR communication LED

  // --- docking ---
  double connector_offset_m = 0.0;   // docking connector from the robot's centre
  double dock_lateral_tolerance_m = 0.0;  // misalignment the docking unit absorbs
  double dock_angle_tolerance_deg = 0.0;
  double dock_gap_tolerance_m = 0.0;      // face-to-face gap still counted as "in position"
  double dock_capture_gap_m = 0.0;        // gap within which a lock starts closing on a robot
  int docking_steps = 0;           // control steps for the lock to close
  int undocking_steps = 0;         // control steps for the lock to open

  // --- protocol timing the controller will use (kept here so that every
  //     calibration constant has one home) ---
  int recruitment_period_steps = 0;   // MSG-Recruitment repeat on each recruiting face
  int inrange_silence_steps = 0;      // silence on a face after MSG-InRange (timer T_i)
};

/// The calibration defaults (see sim_def.cpp for the source of each).
SimDef default_sim_def();

}  // namespace morphcheck::sim
