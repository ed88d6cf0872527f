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

#include "morphcheck/model/newcomer.hpp"
#include "morphcheck/model/organism_robot.hpp"

namespace morphcheck::model {

/// What every robot stores before it starts (paper §4.2: all robots hold
/// the same information about the organism).
struct Knowledge {
  ProtocolDef protocol;
  organisms::Tree target;
  SingleEntryPlan plan;
  static std::shared_ptr<const Knowledge> of(const ProtocolDef& def, const organisms::Tree& target);
};

/// One event for one robot: a swarm-mode event, an organism-mode event, or
/// the seed decision (table 2, #13).
struct RobotEvent {
  enum class Type : std::uint8_t { Newcomer, Organism, BecomeSeed };
  Type type = Type::Newcomer;
  NewcomerEvent newcomer = NewcomerEvent::HeardRecruitment;
  OrganismInput organism;
  std::string sequence;  // InfoReceived, multiple entries: the sequence as it came over the bus

  static RobotEvent of(NewcomerEvent e) { RobotEvent r; r.type = Type::Newcomer; r.newcomer = e; return r; }
  static RobotEvent of(const OrganismInput& in, std::string sequence = {});
  static RobotEvent become_seed() { RobotEvent r; r.type = Type::BecomeSeed; return r; }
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
};

class Robot {
 public:
  explicit Robot(std::shared_ptr<const Knowledge> knowledge);

  RobotOutput handle(const RobotEvent& event);

  bool in_organism() const { return in_organism_; }
  const Newcomer& swarm() const { return swarm_; }
  const OrganismRobot& organism() const { return organism_; }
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
};

}  // namespace morphcheck::model
