#pragma once
// The protocol controller: one per robot, owning a model::Robot facade (the
// protocol core the checker explores). It turns sensor readings into core
// events and the core's outputs into motion, beacons, IR messages, lock
// requests and bus messages. It decides nothing about protocol states: every
// state change comes from model::Robot::handle (the face timers run in the
// facade, ticked once a period); what lives here is sensing (thresholds,
// which face heard what, from whom) and acting (skills per state).
#include <array>
#include <cstdint>
#include <functional>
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

/// A message on the bus between two welded robots (docs/model-semantics.md, "Steps": bus
/// messages). Carried by the controller layer, delivered at the next step.
struct BusMessage {
  enum class Kind : std::uint8_t {
    NewRobotAttached,
    OrganismInfo,
    InfoAck,   // hardened: the child acknowledges its organism information
    AttachedAck,  // hardened single entry: a neighbour acknowledges a MSG-NewRobotAttached
  };
  Kind kind = Kind::NewRobotAttached;
  BodyId from = kNoBody;
  model::OrganismInfo info;   // OrganismInfo, single entry
  std::string sequence;       // OrganismInfo, multiple entries
  int attached_count = 0;     // NewRobotAttached and AttachedAck, hardened single entry: the organism's count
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
  /// Scripted bus-loss (the replay): asked for every message at advance(); true loses it.
  void set_drop(std::function<bool(BodyId to, const BusMessage&)> rule) { drop_ = std::move(rule); }

 private:
  std::function<bool(BodyId, const BusMessage&)> drop_;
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
  int give_ups = 0;        // ... of which the stuck-docking give-up (no lock for 10 s in Docking), not the stall detector
  int undockings = 0;      // Disassembly: the core took this robot back to the swarm
  int undocked_heard = 0;  // Disassembly: a child's MSG-UnDocked freed one of this robot's faces
  int children_lost = 0;   // Disassembly, hardened: a face freed by T_u, its child's MSG-UnDocked lost
};

/// The controller's own sensing timers (ours, not the paper's: the Stage
/// controller's are not published), in control steps. Public so that the
/// replay derives its deadlock window from them (sim/replay.hpp).
struct ControllerTimers {
  static constexpr int recruitment_gone_periods = 3;   // LocateBeacon gives up after 3 missed MSG-Recruitment periods
  static constexpr int beacon_lost_steps = 20;         // Alignment: 2 s without any beacon on the detectors
  static constexpr int socket_forget_steps = 60;       // the socket's signal not heard for 6 s
  // Hardened T_u: a child's docking unit open this long (10 s) with no
  // MSG-UnDocked from it means the child left and its message was lost. A
  // child that leaves normally says so about 2.4 s (its back-off) after the
  // link opens.
  static constexpr int child_gone_steps = 100;
  // A newcomer pressed flush in Docking whose lock has not started closing in
  // five docking times (10 s) is stuck: its stall detector fires (table 2, #11)
  // even though its wheels are still, because the docking skill holds them.
  static constexpr int docking_stuck_factor = 5;
};

class ProtocolController final : public RobotController {
 public:
  struct Shared {
    std::shared_ptr<const model::Knowledge> knowledge;
    Bus* bus = nullptr;
    BodyId socket = kNoBody;
    bool socket_taken = false;     // set by the owner once a seed has docked onto the socket
    BodyId seed = kNoBody;         // ... and which robot that was (the first lock to close)
    int shape = 0;                 // which of the known shapes this cycle's seed chooses (paper s. 5:
                                   // at random; the owner draws it from the run's seeded stream)
    /// Steps a newcomer flush in Docking waits for its lock to start closing
    /// before its stall detector fires (ours, not the paper's: table 2 has
    /// no way out of Docking but the lock); 0: it waits for ever, as the
    /// abstract model's Docking does without the `stall` fault (the replay).
    /// Negative: the default, five docking times.
    int docking_give_up_steps = -1;
    /// Called with every event the robot's facade is fed and what it did
    /// (the replay watches the core's steps through it); empty: nobody.
    std::function<void(BodyId, const model::RobotEvent&, const model::RobotOutput&)> on_event;
  };
  explicit ProtocolController(const Shared* shared);

  ControlOutput control(const ControlInput& in) override;

  const model::Robot& robot() const { return robot_; }
  bool is_seed() const { return seed_; }
  const ProtocolCounters& counters() const { return counters_; }
  /// The environment switches the organism to Disassembly (paper s. 5:
  /// "all robots in the organism are switched to state Disassembly"): at
  /// its next control step an organism robot hands the core its
  /// `disassembly-required` event; the core does the rest.
  void order_disassembly() { disassembly_ordered_ = true; }
  /// Scene set-up (the replay): the robot stands already locked onto the
  /// socket (Shared::seed names it) and becomes the seed at its first step.
  void start_as_seed() { seeking_ = Seeking::socket; }

 private:
  enum class Seeking : std::uint8_t { no, socket, docking };
  model::RobotOutput feed(const model::RobotEvent& e);
  void swarm_step(const ControlInput& in, ControlOutput& out);
  void organism_step(const ControlInput& in, ControlOutput& out);
  void disassembly_step(const ControlInput& in, ControlOutput& out);
  void act_on(const model::DisassemblyStep& d, const ControlInput& in, ControlOutput& out);
  void forget_organism();
  void seek_socket(const ControlInput& in, ControlOutput& out);
  void act_on(const model::RobotOutput& o, const ControlInput& in, ControlOutput& out);
  void send(ControlOutput& out, model::Message m, FaceMask faces, BodyId to = kNoBody);

  const Shared* shared_;
  BodyId self_ = kNoBody;   // for Shared::on_event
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
  // Organism mode: per face (sim Face index) the latch seen last step and
  // the hardened grantee (whom MSG-Grant and the release acknowledgement
  // are addressed to, and whose messages are from_grantee).
  std::array<LatchState, kFaceCount> latch_seen_{};
  std::array<bool, kFaceCount> lock_requested_{};   // a lock asked for last step
  std::array<bool, kFaceCount> lock_requested_now_{};   // ... and in this one
  int docking_steps_ = 0;                           // steps in Docking without a lock closing on us
  std::array<BodyId, kFaceCount> grantee_{};
  // Disassembly: who was docked on each face when it began (MSG-UnDocked
  // from them is from_child), how long each such face's link has been open,
  // and the back-off manoeuvre.
  bool disassembly_ordered_ = false;
  std::array<BodyId, kFaceCount> child_at_{};
  std::array<int, kFaceCount> child_link_open_steps_{};
  BackOff back_off_;
  std::vector<model::Message> pending_;   // one-shot messages to send at the next step
  ProtocolCounters counters_;
};

}  // namespace morphcheck::sim
