#pragma once
// The protocol controller: one per robot, owning a model::Robot facade (the
// protocol core the checker explores). It turns sensor readings into core
// events and the core's outputs into motion, beacons, IR messages, lock
// requests and bus messages. It decides nothing about protocol states: every
// state change comes from model::Robot::handle; what lives here is sensing
// (thresholds, timers, which face heard what) and acting (skills per state).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morphcheck/model/robot.hpp"
#include "morphcheck/sim/controller.hpp"
#include "morphcheck/sim/skills.hpp"

namespace morphcheck::sim {

/// Every protocol token travels as its model::Message number; the socket's
/// own "I am the power socket" signal (not a protocol message) gets its own.
constexpr MessageKind kind_of(model::Message m) { return static_cast<MessageKind>(m); }
inline constexpr MessageKind kSocketSignal = 200;

/// A message on the bus between two welded robots (model.md §2: bus
/// messages). Carried by the controller layer, delivered at the next step.
struct BusMessage {
  enum class Kind : std::uint8_t { NewRobotAttached, OrganismInfo };
  Kind kind = Kind::NewRobotAttached;
  BodyId from = kNoBody;
  model::OrganismInfo info;   // OrganismInfo, single entry
  std::string sequence;       // OrganismInfo, multiple entries
};

/// The organism's bus: messages posted in one step are read in the next, so
/// the order robots are called in does not matter.
class Bus {
 public:
  void post(BodyId to, BusMessage m) { next_[to].push_back(std::move(m)); }
  /// Called by the world's owner after each World::step.
  void advance();
  std::vector<BusMessage> take(BodyId robot);
  void resize(std::size_t bodies) { now_.resize(bodies); next_.resize(bodies); }
  /// bus-loss: each message lost with this chance (from the bus's own stream).
  void set_loss(double chance, std::uint64_t seed);

 private:
  std::vector<std::vector<BusMessage>> now_, next_;
  double loss_ = 0.0;
  std::uint64_t rng_state_ = 0;
};

/// What a controller tells its owner (for events and the summary). Counted
/// from the core's outputs, not decided here.
struct ProtocolCounters {
  int dockings = 0;        // LockSensed handled: this robot joined
  int expellings = 0;      // HeardExpelling handled
  int recoveries = 0;      // Stalled handled
};

class ProtocolController final : public RobotController {
 public:
  struct Shared {
    std::shared_ptr<const model::Knowledge> knowledge;
    Bus* bus = nullptr;
    BodyId socket = kNoBody;
    bool socket_taken = false;     // set by the owner once a seed has docked onto the socket
    BodyId seed = kNoBody;         // ... and which robot that was (the first lock to close)
  };
  explicit ProtocolController(const Shared* shared);

  ControlOutput control(const ControlInput& in) override;

  const model::Robot& robot() const { return robot_; }
  bool is_seed() const { return seed_; }
  const ProtocolCounters& counters() const { return counters_; }
  /// Disassembly: the robot goes back to the swarm with a fresh facade
  /// (for the next shape), backing off first.
  void reset(const Shared* shared);

 private:
  enum class Seeking : std::uint8_t { no, socket, docking };
  model::RobotOutput feed(const model::RobotEvent& e);
  void swarm_step(const ControlInput& in, ControlOutput& out);
  void organism_step(const ControlInput& in, ControlOutput& out);
  void seek_socket(const ControlInput& in, ControlOutput& out);
  void act_on(const model::RobotOutput& o, const ControlInput& in, ControlOutput& out);
  void send(ControlOutput& out, model::Message m, FaceMask faces);

  const Shared* shared_;
  model::Robot robot_;
  bool seed_ = false;
  Seeking seeking_ = Seeking::no;
  std::uint64_t socket_heard_step_ = 0;
  // Sensing memory (not protocol memory).
  double bearing_ = 0.0;
  std::uint64_t recruitment_heard_step_ = 0;
  int beacon_missing_steps_ = 0;
  RandomWalk walk_;
  StallDetector stall_;
  Recover recover_;
  bool recover_running_ = false;
  // Not a protocol state: after disassembly, or after getting stuck on the
  // way to the socket, the robot backs off and turns before anything else.
  enum class Leaving : std::uint8_t { no, pending, running };
  Leaving leaving_ = Leaving::no;
  // Organism mode: per face (sim Face index) the latch seen last step, the
  // T_i timer and the hardened grantee.
  std::array<LatchState, kFaceCount> latch_seen_{};
  std::array<bool, kFaceCount> lock_requested_{};   // a lock asked for last step
  int docking_steps_ = 0;                           // steps in Docking without a lock closing on us
  std::array<std::uint64_t, kFaceCount> paused_since_{};
  std::array<bool, kFaceCount> paused_{};
  std::array<BodyId, kFaceCount> grantee_{};
  std::array<std::uint64_t, kFaceCount> grantee_heard_step_{};
  std::vector<model::Message> pending_;   // one-shot messages to send at the next step
  ProtocolCounters counters_;
};

}  // namespace morphcheck::sim
