#pragma once
// The robot facade: one object per robot, events in, actions out. It holds
// a robot's whole controller memory, in swarm mode and in organism mode, and
// runs the protocol core (newcomer.hpp, organism_robot.hpp) on every event.
// The Box2D controller drives robots through it; the checker's traces can
// be replayed through it (tests/model/facade_replay_test.cpp), which is how
// we know the abstract model holds no rule of its own.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/model/disassembly.hpp"
#include "morphcheck/model/face_timers.hpp"
#include "morphcheck/model/newcomer.hpp"
#include "morphcheck/model/organism_robot.hpp"

namespace morphcheck::model {

/// One of the pre-defined shapes every robot stores, with its node lists.
struct KnownShape {
  organisms::Tree tree;
  SingleEntryPlan plan;
};

/// What every robot stores before it starts (paper §4.2: all robots hold
/// the same information about the organism; §5: the seed chooses one shape
/// of a set of pre-defined structures). `target` and `plan` are shape 0.
struct Knowledge {
  ProtocolDef protocol;
  organisms::Tree target;
  SingleEntryPlan plan;
  std::vector<KnownShape> shapes;   // at least one; shapes[0] is target
  FaceTimerSteps timers;            // how long T_i and T_g run, in ticks
  static std::shared_ptr<const Knowledge> of(const ProtocolDef& def, const organisms::Tree& target);
  /// A set of shapes to choose from (not empty).
  static std::shared_ptr<const Knowledge> of(const ProtocolDef& def, const std::vector<organisms::Tree>& shapes,
                                             FaceTimerSteps timers = {});
};

/// A robot's bus links in organism mode: one per face to a child, and its
/// front, to its parent.
inline constexpr int kBusLinks = organisms::kSideCount + 1;
inline constexpr int kFrontLink = organisms::kSideCount;
inline int bus_link(bool front, Side side) { return front ? kFrontLink : static_cast<int>(side); }

/// One event for one robot: a swarm-mode event, an organism-mode event, the
/// seed decision (table 2, #13) or a disassembly event (#5, #6).
struct RobotEvent {
  enum class Type : std::uint8_t { Newcomer, Organism, BecomeSeed, Disassembly, InfoAcked, AttachedAcked };
  Type type = Type::Newcomer;
  NewcomerEvent newcomer = NewcomerEvent::HeardRecruitment;
  OrganismInput organism;
  std::string sequence;  // InfoReceived, multiple entries: the sequence as it came over the bus
  DisassemblyInput disassembly;
  int shape = 0;         // BecomeSeed: which of the known shapes the seed chose
  Side acked = Side::Back;  // InfoAcked (hardened): the face whose child acknowledged its information
  int acked_link = 0;       // AttachedAcked (hardened): the bus link whose neighbour acknowledged
  int acked_count = 0;      // AttachedAcked: the count the acknowledged MSG-NewRobotAttached carried

  static RobotEvent of(NewcomerEvent e) { RobotEvent r; r.type = Type::Newcomer; r.newcomer = e; return r; }
  static RobotEvent of(const OrganismInput& in, std::string sequence = {});
  static RobotEvent of(const DisassemblyInput& in) { RobotEvent r; r.type = Type::Disassembly; r.disassembly = in; return r; }
  static RobotEvent become_seed(int shape = 0) { RobotEvent r; r.type = Type::BecomeSeed; r.shape = shape; return r; }
  static RobotEvent info_acked(Side s) { RobotEvent r; r.type = Type::InfoAcked; r.acked = s; return r; }
  static RobotEvent attached_acked(int link, int count) {
    RobotEvent r;
    r.type = Type::AttachedAcked;
    r.acked_link = link;
    r.acked_count = count;
    return r;
  }
};

/// The words a trace uses for an event: a name ("heard-in-range"), the face
/// concerned ("back", "left", "right", "front" or ""), and its payload.
struct EventWords {
  std::string name;
  std::string face;
  bool in_position = true;
  std::optional<int> count;
  std::optional<std::string> sequence;
};
EventWords words_of(const RobotEvent& e);
/// The inverse of words_of; nullopt for words that name no event.
std::optional<RobotEvent> event_from_words(const EventWords& w);

struct RobotOutput {
  bool handled = false;
  Message sent = Message::None;  // swarm mode: the IR message this step sent
  bool joined = false;           // the robot docked and is now in organism mode
  OrganismStep organism;         // organism mode: faces, lock, grant, bus messages (views into this robot)
  DisassemblyStep disassembly;   // Disassembly: unlock, back off, MSG-UnDocked, back to the swarm
  bool ack_info = false;         // hardened: acknowledge the organism information just heard, to its sender
  bool ack_attached = false;     // hardened single entry: acknowledge the MSG-NewRobotAttached just heard
};

class Robot {
 public:
  explicit Robot(std::shared_ptr<const Knowledge> knowledge);

  RobotOutput handle(const RobotEvent& event);
  /// One control period passes: the face timers the core runs count down;
  /// the ones that run out are returned as the events they fire, for the
  /// caller to handle (face_timers.hpp says which timer runs when).
  std::vector<RobotEvent> tick();

  bool in_organism() const { return in_organism_; }
  const Newcomer& swarm() const { return swarm_; }
  const OrganismRobot& organism() const { return organism_; }
  /// Organism mode, switched to Disassembly (organism events are then not handled).
  bool disassembling() const { return disassembling_; }
  const Disassembling& disassembly() const { return disassembly_; }
  /// Organism mode: which of the known shapes its organism grows (the seed's
  /// choice, handed down with the organism information).
  int shape() const { return shape_; }
  const KnownShape& known_shape() const;
  /// Hardened, organism mode: the handover it keeps repeating to the child
  /// on this face until the child acknowledges it (docs/protocol-variants.md,
  /// "Retransmission"); nullopt when there is none.
  const std::optional<Handover>& repeated_handover(Side s) const { return unacked_[static_cast<int>(s)]; }
  /// Hardened single entry, organism mode: the count of the
  /// MSG-NewRobotAttached it keeps repeating on bus link `link` until the
  /// neighbour there acknowledges it; 0 when there is none. Set on every link
  /// the core passes the message on to (a link with no robot behind it, such
  /// as the seed's front, is the sender's to skip).
  int repeated_attached(int link) const { return attached_unacked_[static_cast<std::size_t>(link)]; }
  /// Ticks left on a face's timer; 0 when it runs none.
  int timer_left(Side s) const { return timer_left_[static_cast<int>(s)]; }
  /// Swarm mode: what it keeps repeating now.
  Repeats repeats() const;
  /// Its local state in the words traces use.
  std::string describe() const;

 private:
  std::shared_ptr<const Knowledge> knowledge_;
  bool in_organism_ = false;
  Newcomer swarm_;
  OrganismRobot organism_;
  std::string sequence_;  // the storage organism_.sequence views
  bool disassembling_ = false;
  Disassembling disassembly_;
  int shape_ = 0;
  std::array<int, organisms::kSideCount> timer_left_{};
  std::array<std::optional<Handover>, organisms::kSideCount> unacked_{};
  std::array<int, kBusLinks> attached_unacked_{};
  bool seed_ = false;
  void repeat_attached(const OrganismStep& step);
  void update_timers(const OrganismRobot& before, const OrganismInput& in, bool handled);
};

}  // namespace morphcheck::model
