#pragma once
// Switchable faults (docs/model-semantics.md, "The world"). Each is an environment event the model
// offers wherever it can happen; what it changes is up to the protocol (a
// retransmitting variant may only repeat a step). docs/model-semantics.md, "Faults", lists them.

#include <array>
#include <string>
#include <string_view>

#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/protocol.hpp"

namespace morphcheck::model {

struct FaultSet {
  std::array<bool, kMessageKinds> ir_loss{};  // per IR message kind: a copy may be lost
  bool ir_loss_all = false;                   // `ir-loss`: every kind the variant sends
  bool bus_loss = false;                      // a bus message may be lost
  bool stall = false;                         // a robot approaching a face may stall (Recover)
  bool dock_fail = false;                     // the lock may fail to close
  bool crosstalk = false;                     // a message to one face of a recruiter is also heard on a neighbouring face
  bool death = false;                         // a free robot may die where it stands (at most once a run)
  /// A competitor aligning or docking at the same face may knock a robot
  /// out of the docking position (Recover). Box2D has never shown it: a
  /// robot in Docking stands flush against the face, and the competitor
  /// behind it loses the beacon (docs/findings.md, "What physics shows").
  bool jostle = false;

  bool loses(Message m) const { return ir_loss[static_cast<int>(m)]; }
  bool any() const;
  friend bool operator==(const FaultSet&, const FaultSet&) = default;
};

/// Parses a comma-separated list: `none`, `ir-loss` (every IR kind),
/// `ir-loss:KIND` (KIND one of in-range, docking-ready, expelling,
/// recruitment, grant, release), `bus-loss`, `stall`, `dock-fail`,
/// `crosstalk`, `death`, `jostle`. Throws std::invalid_argument naming the bad word
/// and what was expected.
FaultSet parse_faults(std::string_view list);
/// Refuses a fault that can never happen under this protocol (a message
/// kind the variant never sends), with the reason; `ir-loss` alone keeps
/// only the kinds the variant sends. Throws std::invalid_argument.
FaultSet faults_for(const ProtocolDef& def, FaultSet faults);
/// The canonical text of a fault set, `none` when empty.
std::string to_string(const FaultSet& faults);

}  // namespace morphcheck::model
