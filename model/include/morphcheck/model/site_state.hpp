#pragma once
// The decoded pieces of a global state: one record per candidate site (a
// recruiter's face, the messages in flight to it, its child) and one per
// free robot (its controller memory and its body in the world).

#include <cstdint>
#include <string>

#include "morphcheck/model/newcomer.hpp"
#include "morphcheck/model/recruiter.hpp"
#include "morphcheck/model/world.hpp"

namespace morphcheck::model {

/// The robot docked at a filled site, as far as the organism is concerned.
enum class ChildPhase : std::uint8_t {
  None,       // the site is not filled
  Phantom,    // the lock closed with no robot in it
  AwaitInfo,  // a robot is latched; its organism info is on the bus once it has noticed
  Informed,   // it has its organism info (and, multiple entries, opened its faces)
  InfoLost,   // the organism info was lost on the bus (bus-loss)
  /// Single entry: the lock handed the robot a count other than its node's,
  /// so it takes another node's ID; the run ends here (off its target).
  Misinformed,
};
std::string_view to_string(ChildPhase p);

struct SiteState {
  Face face;                      // the recruiter's face: its controller memory
  bool in_range_pending = false;  // a copy of MSG-InRange in flight to this face (paper: the one-shot; hardened: a stale copy)
  bool ready_pending = false;     // a copy of MSG-DockingReady in flight to this face
  ChildPhase child = ChildPhase::None;
  friend bool operator==(const SiteState&, const SiteState&) = default;
};

/// A free robot: its controller memory, the site it is heading for, and the
/// world's facts about its body.
struct FreeRobot {
  bool present = false;  // false: an empty slot (no robot)
  Newcomer robot;
  std::uint8_t site = 0; // meaningful while it heads for, stands at, or releases a site
  Spot spot = Spot::Away;
  bool locked = false;   // world: the latch of its site has closed on it (it has not noticed yet)
  bool dead = false;     // fault: it died; its body stays at its spot
  friend bool operator==(const FreeRobot&, const FreeRobot&) = default;
};

/// "Alignment", "Docking (locked)", "Recover (releasing) at the docking position" ...
std::string describe_free_state(const FreeRobot& f);
/// Whether the robot's record refers to a site.
bool has_site(const FreeRobot& f);
/// A live body in docking pose at its site: what a latch there catches.
inline bool in_docking_pose(const FreeRobot& f) {
  return f.present && !f.locked && f.spot == Spot::DockingPosition &&
         (f.robot.state == SwarmState::Docking || f.robot.state == SwarmState::Recover);
}

}  // namespace morphcheck::model
