#include "replay_faults.hpp"

#include <algorithm>

namespace morphcheck::sim {

std::size_t ReplayFaults::arm_drop(BodyId sender, MessageKind kind, BodyId receiver) {
  drops_.push_back({sender, kind, receiver, false, 0, 0});
  return drops_.size() - 1;
}

void ReplayFaults::set_stalled(BodyId robot, bool on) {
  const auto it = std::find(stalled_.begin(), stalled_.end(), robot);
  if (on && it == stalled_.end()) stalled_.push_back(robot);
  if (!on && it != stalled_.end()) stalled_.erase(it);
}

bool ReplayFaults::drop(const IrMessage& m, BodyId receiver, std::uint64_t occurrence) {
  bool lost = false;
  for (Drop& d : drops_) {
    if (d.sender != m.sender || d.kind != m.kind) continue;
    if (d.receiver != kNoBody && d.receiver != receiver) continue;
    if (!d.struck) {
      // The first copy the channel carries after arming is the trace's.
      d.struck = true;
      d.step = step_;
      d.occurrence = occurrence;
    }
    // One send is every face's copy, delivered in one step.
    if (d.step == step_ && d.occurrence == occurrence) lost = true;
  }
  return lost;
}

bool ReplayFaults::lock_fails(BodyId body, Face face, BodyId partner) {
  for (LockFailure& f : lock_failures_) {
    if (f.used || f.body != body || f.face != face) continue;
    (void)partner;
    f.used = true;
    return true;
  }
  return false;
}

bool ReplayFaults::stalled(BodyId robot, std::uint64_t) {
  return std::find(stalled_.begin(), stalled_.end(), robot) != stalled_.end();
}

bool ReplayFaults::dead(BodyId robot, std::uint64_t) { return std::find(dead_.begin(), dead_.end(), robot) != dead_.end(); }

}  // namespace morphcheck::sim
