#include "morphcheck/sim/fault_injector.hpp"

#include <algorithm>

namespace morphcheck::sim {
namespace {

bool in_window(const std::vector<RuleFaults::Window>& windows, BodyId robot, std::uint64_t step, bool for_ever) {
  return std::any_of(windows.begin(), windows.end(), [&](const RuleFaults::Window& w) {
    return (w.robot == kNoBody || w.robot == robot) && step >= w.from && (for_ever || step < w.to);
  });
}

}  // namespace

bool RuleFaults::drop(const IrMessage& m, BodyId receiver, std::uint64_t occurrence) {
  return std::any_of(drops.begin(), drops.end(), [&](const Drop& d) {
    return (d.kind < 0 || d.kind == m.kind) && (d.sender == kNoBody || d.sender == m.sender) &&
           (d.receiver == kNoBody || d.receiver == receiver) &&
           (d.occurrence < 0 || static_cast<std::uint64_t>(d.occurrence) == occurrence);
  });
}

FaceMask RuleFaults::crosstalk(const IrMessage&, BodyId, FaceMask channels) {
  if (!crosstalk_to_neighbours) return 0;
  FaceMask extra = 0;
  for (Face f : kFaces) {
    if (!has(channels, f)) continue;
    extra = static_cast<FaceMask>(extra | bit(static_cast<Face>((index(f) + 1) % 4)) |
                                  bit(static_cast<Face>((index(f) + 3) % 4)));
  }
  return static_cast<FaceMask>(extra & ~channels);
}

bool RuleFaults::lock_fails(BodyId body, Face, BodyId partner) {
  return std::find(failing_locks.begin(), failing_locks.end(), body) != failing_locks.end() ||
         std::find(failing_locks.begin(), failing_locks.end(), partner) != failing_locks.end();
}

bool RuleFaults::stalled(BodyId robot, std::uint64_t step) { return in_window(stalls, robot, step, false); }
bool RuleFaults::dead(BodyId robot, std::uint64_t step) { return in_window(deaths, robot, step, true); }

}  // namespace morphcheck::sim
