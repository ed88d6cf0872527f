#pragma once
// The free robot's controller (swarm mode of Fig. 4): one deterministic step
// per event. The abstract model calls it, and so does the robot facade
// (robot.hpp) that the Box2D controller drives.

#include <cstdint>
#include <string>
#include <string_view>

#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/protocol.hpp"

namespace morphcheck::model {

enum class SwarmState : std::uint8_t { Flocking, LocateBeacon, Alignment, Docking, Recover };
std::string_view to_string(SwarmState s);

/// A free robot's memory: its FSM state and the hardened variant's flags.
/// Nothing here is a fact of the world (where the robot stands, whether a
/// latch has closed on it): the controller only knows what it sensed.
struct Newcomer {
  SwarmState state = SwarmState::Flocking;
  bool granted = false;    // hardened: the recruiter reserved its face for this robot
  bool releasing = false;  // hardened, in Recover: still telling the recruiter it gave up
  friend bool operator==(const Newcomer&, const Newcomer&) = default;
};

enum class NewcomerEvent : std::uint8_t {
  HeardRecruitment,  // MSG-Recruitment heard (table 2, #1)
  RecruitmentGone,   // no MSG-Recruitment any more, or a collision (#2)
  BeaconSeen,        // docking beacon detected (#3)
  BeaconLost,        // beacon no longer seen (#7)
  HeardExpelling,    // MSG-Expelling heard (#7)
  Granted,           // hardened: MSG-Grant addressed to this robot
  Aligned,           // aligned and ready to dock (#4)
  LockSensed,        // a latch closed on this robot's front face (#8)
  Stalled,           // the robot is stuck (#11)
  Recovered,         // recovery manoeuvre done (#12)
  ReleaseAcked,      // hardened: the recruiter confirmed the release
};
inline constexpr int kNewcomerEvents = 11;
std::string_view to_string(NewcomerEvent e);
/// The machine name used in trace files ("heard-recruitment", ...).
std::string_view event_name(NewcomerEvent e);

struct NewcomerStep {
  bool handled = false;           // false: the event means nothing in this state
  Newcomer next;
  Message sent = Message::None;   // IR message sent by this step (one-shot, or the first copy of a repeated one)
  bool joins_organism = false;    // the robot is now part of the organism (organism mode, not yet informed)
};

/// One step of the free robot's controller.
NewcomerStep newcomer_step(const ProtocolDef& def, const Newcomer& robot, NewcomerEvent event);

/// The messages a robot in this state keeps repeating (docs/model-semantics.md, "Steps"): paper
/// repeats MSG-Expelling in Alignment; hardened repeats MSG-InRange until it
/// is granted, MSG-DockingReady in Docking and MSG-Release while releasing.
struct Repeats {
  bool expelling = false;
  bool in_range = false;
  bool docking_ready = false;
  bool release = false;
};
Repeats newcomer_repeats(const ProtocolDef& def, const Newcomer& robot);

/// The robot's local state in words, e.g. "Alignment (granted)"; the same
/// text in traces and in a facade's description.
std::string describe(const Newcomer& robot);

}  // namespace morphcheck::model
