#pragma once
// The messages of docs/model-semantics.md, "Steps": IR tokens between undocked robots, and bus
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
  ReleaseAck,       // IR, hardened only: the recruiter confirms a release, to its sender (a kind of its own,
                    // so a robot that is releasing never takes another robot's MSG-Release for its answer)
};
inline constexpr int kMessageKinds = 11;

std::string_view to_string(Message m);
/// The paper's spelling, e.g. "MSG-InRange".
std::string_view wire_name(Message m);
bool is_bus_message(Message m);

}  // namespace morphcheck::model
