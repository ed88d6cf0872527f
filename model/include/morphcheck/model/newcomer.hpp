#pragma once
// The free robot's controller (swarm mode of Fig. 4): one deterministic step
// per event. The abstract model calls it, and so will the Box2D controller.

#include <cstdint>
#include <string_view>

#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/protocol.hpp"

namespace morphcheck::model {

enum class SwarmState : std::uint8_t { Flocking, LocateBeacon, Alignment, Docking, Recover };
std::string_view to_string(SwarmState s);

/// A free robot's memory: its FSM state and the hardened variant's flags.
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
  LockSensed,        // the recruiter's lock closed on this robot (#8)
  Stalled,           // the robot is stuck (#11)
  Recovered,         // recovery manoeuvre done (#12)
  ReleaseAcked,      // hardened: the recruiter confirmed the release
};
std::string_view to_string(NewcomerEvent e);

struct NewcomerStep {
  bool handled = false;           // false: the event means nothing in this state
  Newcomer next;
  Message sent = Message::None;   // IR message sent by this step
  bool joins_organism = false;    // the robot is now part of the organism
};

/// One step of the free robot's controller.
NewcomerStep newcomer_step(const ProtocolDef& def, const Newcomer& robot, NewcomerEvent event);

}  // namespace morphcheck::model
