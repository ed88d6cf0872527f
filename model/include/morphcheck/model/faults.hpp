#pragma once
// Switchable faults (model.md §3). Each widens what the environment may do.

#include <array>
#include <string>
#include <string_view>

#include "morphcheck/model/messages.hpp"

namespace morphcheck::model {

struct FaultSet {
  std::array<bool, kMessageKinds> ir_loss{};  // per IR message kind: a copy may be lost
  bool bus_loss = false;                      // a bus message may be lost
  bool stall = false;                         // a robot approaching a face may stall (Recover)
  bool dock_fail = false;                     // the lock may fail to close

  bool loses(Message m) const { return ir_loss[static_cast<int>(m)]; }
  bool any() const;
  friend bool operator==(const FaultSet&, const FaultSet&) = default;
};

/// Parses a comma-separated list: `none`, `ir-loss` (every IR kind),
/// `ir-loss:KIND` (KIND one of in-range, docking-ready, expelling,
/// recruitment, grant, release), `bus-loss`, `stall`, `dock-fail`.
/// Throws std::invalid_argument naming the bad word and what was expected.
FaultSet parse_faults(std::string_view list);
/// The canonical text of a fault set, `none` when empty.
std::string to_string(const FaultSet& faults);

}  // namespace morphcheck::model
