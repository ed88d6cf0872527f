#pragma once
// The decoded pieces of a global state: one record per candidate site (a
// recruiter's face) and one per free robot.

#include <cstdint>
#include <string>

#include "morphcheck/model/newcomer.hpp"
#include "morphcheck/model/recruiter.hpp"

namespace morphcheck::model {

/// The robot docked at a filled site, as far as the organism is concerned.
enum class ChildPhase : std::uint8_t {
  None,       // the site is not filled
  Phantom,    // the lock closed with no robot in it (a stale MSG-DockingReady)
  AwaitInfo,  // docked; the organism info is on its way over the bus
  Informed,   // has its organism info (and, multiple entries, opened its faces)
  InfoLost,   // the organism info was lost on the bus (bus-loss)
};
std::string_view to_string(ChildPhase p);

struct SiteState {
  Face face;
  bool in_range_pending = false;  // paper: an MSG-InRange in flight to this face
  bool ready_pending = false;     // paper: an MSG-DockingReady in flight to this face
  ChildPhase child = ChildPhase::None;
  friend bool operator==(const SiteState&, const SiteState&) = default;
};

/// A free robot: its controller memory, the site it is heading for, and
/// whether the recruiter's lock has closed on it (before it noticed).
struct FreeRobot {
  bool present = false;  // false: an empty slot (no robot)
  Newcomer robot;
  std::uint8_t site = 0; // meaningful in LocateBeacon, Alignment, Docking and releasing Recover
  bool locked = false;
  friend bool operator==(const FreeRobot&, const FreeRobot&) = default;
};

/// "Alignment", "Docking (locked)", "Recover (releasing)" ...
std::string describe_free_state(const FreeRobot& f);
bool has_site(const Newcomer& n);

}  // namespace morphcheck::model
