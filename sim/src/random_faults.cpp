#include "morphcheck/sim/random_faults.hpp"

#include "morphcheck/sim/noise.hpp"

namespace morphcheck::sim {

// A chance of 0 draws nothing, so a fault that is off does not shift the
// stream of those that are on.
bool RandomFaults::happens(double chance) { return chance > 0.0 && uniform01(rng_) < chance; }

bool RandomFaults::drop(const IrMessage& m, BodyId, std::uint64_t) { return happens(rates_.loss[m.kind]); }

FaceMask RandomFaults::crosstalk(const IrMessage&, BodyId, FaceMask channels) {
  if (!happens(rates_.crosstalk)) return 0;
  FaceMask extra = 0;
  for (Face f : kFaces) {
    if (has(channels, f)) {
      extra = static_cast<FaceMask>(extra | bit(static_cast<Face>((index(f) + 1) % 4)) |
                                    bit(static_cast<Face>((index(f) + 3) % 4)));
    }
  }
  return static_cast<FaceMask>(extra & ~channels);
}

bool RandomFaults::lock_fails(BodyId, Face, BodyId) { return happens(rates_.lock_failure); }

bool RandomFaults::stalled(BodyId robot, std::uint64_t step) {
  auto it = stalled_until_.find(robot);
  if (it != stalled_until_.end() && step < it->second) return true;
  if (!happens(rates_.stall_per_step)) return false;
  stalled_until_[robot] = step + rates_.stall_steps;
  return rates_.stall_steps > 0;
}

bool RandomFaults::dead(BodyId, std::uint64_t) { return happens(rates_.death_per_step); }

}  // namespace morphcheck::sim
