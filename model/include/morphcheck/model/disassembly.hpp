#pragma once
// Disassembly (organism mode, Fig. 4; table 2, #5 and #6; paper §3.2 and §5),
// as pure functions like the rest of the core: one robot's disassembly state
// and one event in, its next state and its actions out.
//
// The paper: "Disassembling: Robot executes an action sequence to undock from
// the organism if only one of its docking units is connected. It then sends a
// MSG-UnDocked message to the robot previously connected and moves to state
// Flocking. If more than one docking units are connected, it continues to
// wait." So an organism robot switched to Disassembly waits until each child
// it recruited has undocked and said so; then it opens its front lock (the
// link to its parent, or for the seed to the socket), backs away and, the
// undocking procedure completed, sends MSG-UnDocked out of its front to the
// robot it was docked to and goes back to Flocking. Leaves undock first
// because of that rule, not because anyone orders them.
//
// The checker's abstract model explores assembly only and never calls these
// rules (docs/model-semantics.md); the robot facade (robot.hpp) runs them,
// and the Box2D controller drives them through the facade.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/organism_robot.hpp"
#include "morphcheck/model/protocol.hpp"

namespace morphcheck::model {

enum class DisassemblyPhase : std::uint8_t {
  Waiting,     // children still docked: wait for their MSG-UnDocked
  Unlocking,   // the front lock is opening
  BackingOff,  // undocked, moving clear of the organism
};
std::string_view to_string(DisassemblyPhase p);

/// A disassembling robot's memory: its phase and which of its faces still
/// hold a child (back, left, right; the front is the parent link).
struct Disassembling {
  DisassemblyPhase phase = DisassemblyPhase::Waiting;
  std::array<bool, organisms::kSideCount> child{};
  bool child_on(Side s) const { return child[static_cast<int>(s)]; }
  bool any_child() const { return child[0] || child[1] || child[2]; }
  friend bool operator==(const Disassembling&, const Disassembling&) = default;
};

enum class DisassemblyEvent : std::uint8_t {
  Required,          // table 2 #5: the organism is switched to Disassembly (the environment's decision)
  UnDockedReceived,  // MSG-UnDocked heard on a face
  ChildLinkLost,     // hardened: the face's docking unit has been open for T_u and no MSG-UnDocked came
  FrontUnlocked,     // the front docking unit reports open: the robot is free of its parent
  BackedOff,         // clear of the organism: the undocking procedure is completed (table 2 #6)
};
inline constexpr int kDisassemblyEvents = 5;
std::string_view to_string(DisassemblyEvent e);
/// The machine name used in traces and tests ("heard-undocked", ...).
std::string_view event_name(DisassemblyEvent e);

struct DisassemblyInput {
  DisassemblyEvent event = DisassemblyEvent::Required;
  Side side = Side::Back;   // UnDockedReceived, ChildLinkLost: the face concerned
  /// UnDockedReceived, hardened: the message comes from the robot that was
  /// docked on that face (tagged messages carry their sender).
  bool from_child = false;
};

struct DisassemblyStep {
  bool handled = false;
  Disassembling next;
  bool unlock_front = false;      // open the front docking unit
  bool back_off = false;          // start backing away from the organism
  Message sent = Message::None;   // MSG-UnDocked, out of the front, to the robot previously docked there
  bool leaves_organism = false;   // back to swarm mode, in Flocking, with no identity (paper §4.2)
};

/// Table 2 #5 for an organism robot: every face that holds a robot is a
/// child to wait for; a face still recruiting stops (beacon off, no more
/// MSG-Recruitment), since the organism no longer grows. A robot with no
/// child starts undocking at once.
DisassemblyStep begin_disassembly(const ProtocolDef& def, const OrganismRobot& robot);

/// One step of a disassembling robot.
///
/// `paper` frees a face on any MSG-UnDocked heard on it (a 1-byte token says
/// nothing of its sender, so under crosstalk a neighbouring face's message
/// frees the wrong face; one lost MSG-UnDocked and the parent waits for
/// ever). `hardened` frees it only on its own child's MSG-UnDocked, or when
/// the face's docking unit has stayed open for T_u without one (the child
/// left but its message was lost).
DisassemblyStep disassembly_step(const ProtocolDef& def, const Disassembling& robot, const DisassemblyInput& input);

/// The faces an organism robot stops recruiting on when it is switched to
/// Disassembly: every face is Closed (no beacon) unless a robot is locked on it.
OrganismRobot stop_recruiting(const OrganismRobot& robot);

/// "Disassembly (waiting for back, left)", "Disassembly (backing off)".
std::string describe(const Disassembling& robot);

}  // namespace morphcheck::model
