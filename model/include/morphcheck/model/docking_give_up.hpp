#pragma once
// The controller's stuck-docking give-up as a rule of the abstract model
// (docs/model-semantics.md, "The give-up"): a newcomer in Docking whose
// front latch stays open for the give-up time (10 s in our controller)
// stops docking and recovers (the core's NewcomerEvent::Stalled). The
// paper's FSM has no such rule; the option says which form the model takes.

#include <optional>
#include <string_view>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/model/site_state.hpp"

namespace morphcheck::model {

enum class DockingGiveUp : std::uint8_t {
  /// The paper's FSM: Docking is left only by the lock (or a fault).
  Off,
  /// The default: the give-up time (10 s) is far longer than the IR
  /// channel's latency (one control period) and the lock (2 s), so the
  /// timer runs out only once the robot's MSG-DockingReady can no longer
  /// start a lock: delivered and its lock failed or ignored, or lost.
  AfterDelivery,
  /// Untimed: at any moment in Docking while no lock has closed on it (a
  /// superset of after-delivery).
  AnyTime,
};

/// "off", "after-delivery", "any-time".
std::string_view to_string(DockingGiveUp g);
/// The mode named by `text`, or nullopt.
std::optional<DockingGiveUp> parse_docking_give_up(std::string_view text);
/// The default of check, sweep, export and of traces that name none
/// (version 4 on).
inline constexpr DockingGiveUp kDefaultDockingGiveUp = DockingGiveUp::AfterDelivery;

/// How a trace's step text for the give-up begins (describe.cpp writes it,
/// the replay recognises it).
inline constexpr std::string_view kGiveUpEvent = "gave up docking";

/// Whether a robot in Docking at a site whose record is `st`, with no latch
/// closed on it, may give up. After delivery: `paper`'s one-shot
/// MSG-DockingReady is no longer in flight to the face; `hardened` repeats
/// it, so the timer runs out only where its copies start no lock: the face
/// would not lock on its grantee's copy, or every copy may be lost
/// (ir-loss:docking-ready) or every lock fail (dock-fail).
bool may_give_up_docking(const ProtocolDef& def, const FaultSet& faults, DockingGiveUp mode, const SiteState& st);

}  // namespace morphcheck::model
