#pragma once
// A two-robot docking scenario with scripted controllers: a fixed recruiter
// opens its back face, a newcomer finds it by IR bearing, aligns on the
// beacon and docks. Not the protocol (that lives in model/ and plugs in
// later): just enough behaviour to exercise every part of the world.
#include <memory>

#include "morphcheck/sim/skills.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim::scripted {

inline constexpr MessageKind kRecruitment = 1;
inline constexpr MessageKind kDockingReady = 4;

class ScriptedRecruiter final : public RobotController {
 public:
  explicit ScriptedRecruiter(Face face) : face_(face) {}
  ControlOutput control(const ControlInput& in) override {
    ControlOutput out;
    const FaceLink& link = in.sensors.links[index(face_)];
    if (link.latch == LatchState::closed) {
      out.state = "InOrganism";
      return out;
    }
    out.state = "Recruitment";
    out.beacons = bit(face_);
    if (in.step % static_cast<std::uint64_t>(in.def.recruitment_period_steps) == 0) {
      out.messages.push_back({kRecruitment, bit(face_)});
    }
    for (const HeardMessage& m : in.sensors.messages) {
      if (m.message.kind == kDockingReady && has(m.channels, face_) && link.latch == LatchState::open) {
        out.latches.push_back({face_, LatchRequest::Action::lock});
      }
    }
    return out;
  }

 private:
  Face face_;
};

class ScriptedNewcomer final : public RobotController {
 public:
  ControlOutput control(const ControlInput& in) override {
    const SensorReadings& s = in.sensors;
    ControlOutput out;
    if (s.links[index(Face::front)].latch == LatchState::closed) {
      mode_ = Mode::docked;
    }
    switch (mode_) {
      case Mode::wander:
      case Mode::locate: {
        for (const HeardMessage& m : s.messages) {
          if (m.message.kind == kRecruitment) {
            bearing_ = m.bearing;
            mode_ = Mode::locate;
          }
        }
        const AlignCommand a = align_to_beacon(s, in.def);
        if (a.beacon_seen) {
          mode_ = Mode::align;
        } else if (mode_ == Mode::locate) {
          out.wheels = head_for_bearing(bearing_, in.def.wander_speed_mps, in.def);
          bearing_ *= 0.8;  // the bearing is heard every 10 steps; assume we have been turning
        } else {
          out.wheels = walk_.step(s, in.def, in.rng);
        }
        break;
      }
      case Mode::align: {
        const AlignCommand a = align_to_beacon(s, in.def);
        out.wheels = a.wheels;
        if (a.in_position) {
          out.messages.push_back({kDockingReady, bit(Face::front)});
          mode_ = Mode::docking;
        }
        break;
      }
      case Mode::docking:
        out.wheels = docking_approach(s, in.def);
        break;
      case Mode::docked:
        break;
    }
    static constexpr const char* kNames[] = {"Flocking", "LocateBeacon", "Alignment", "Docking", "InOrganism"};
    out.state = kNames[static_cast<int>(mode_)];
    return out;
  }

 private:
  enum class Mode { wander, locate, align, docking, docked };
  Mode mode_ = Mode::wander;
  double bearing_ = 0.0;
  RandomWalk walk_;
};

/// The paper's first docking: a seed at the origin facing +x, docked to the
/// socket ahead of it, opens its back face; the newcomer starts 60 cm behind
/// it, a little to one side, turned away.
struct DockingScene {
  explicit DockingScene(std::uint64_t seed) : world(default_sim_def(), seed) {
    socket = world.add_socket(Pose{0.08, 0.0, 0.0});
    recruiter = world.add_robot(Pose{0.0, 0.0, 0.0}, std::make_unique<ScriptedRecruiter>(Face::back));
    world.weld(socket, Face::back, recruiter);
    newcomer = world.add_robot(Pose{-0.6, 0.05, 0.4}, std::make_unique<ScriptedNewcomer>());
  }
  /// Runs until docked or `seconds` passed; true when docked.
  bool run(double seconds) {
    for (double t = 0; t < seconds; t += world.def().control_period_s) {
      world.step();
      if (world.link(recruiter, Face::back).latch == LatchState::closed) return true;
    }
    return false;
  }
  World world;
  BodyId socket;
  BodyId recruiter;
  BodyId newcomer;
};

}  // namespace morphcheck::sim::scripted
