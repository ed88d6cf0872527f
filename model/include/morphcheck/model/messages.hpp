#pragma once
// The messages of model.md §2: IR tokens between undocked robots, and bus
// messages between docked ones.

#include <cstdint>
#include <string_view>

namespace morphcheck::model {

enum class Message : std::uint8_t {
  None,
  Recruitment,      // IR, repeated by a recruiting face
  InRange,          // IR, one-shot in `paper`: beacon detected
  Expelling,        // IR, repeated in Alignment (paper); by the recruiter to non-granted robots (hardened)
  DockingReady,     // IR, one-shot in `paper`: in position, please lock
  UnDocked,         // IR, one-shot: undocking completed
  Grant,            // IR, hardened only: the face is reserved for the addressee
  Release,          // IR, hardened only: a granted robot gave up
  NewRobotAttached, // bus, propagated through the organism
  OrganismInfo,     // bus: the handover to a newly docked robot
};
inline constexpr int kMessageKinds = 10;

std::string_view to_string(Message m);
/// The model.md spelling, e.g. "MSG-InRange".
std::string_view wire_name(Message m);
bool is_bus_message(Message m);

}  // namespace morphcheck::model
