#pragma once
// Faults at random, at given rates, from their own seeded stream: what the
// checker's --faults words (ir-loss[:KIND], crosstalk, stall, dock-fail,
// death) become in a simulated run. The protocol layer fills the rates (it
// knows which MessageKind is which token); the world asks in a fixed order,
// so the same seed gives the same faults.
#include <array>
#include <cstdint>
#include <random>
#include <unordered_map>

#include "morphcheck/sim/fault_injector.hpp"

namespace morphcheck::sim {

class RandomFaults final : public FaultInjector {
 public:
  struct Rates {
    std::array<double, 256> loss{};  // per MessageKind: chance that one delivery is lost
    double crosstalk = 0.0;          // chance that a delivery is also heard on the neighbouring channels
    double lock_failure = 0.0;       // chance that a lock fails to close
    double stall_per_step = 0.0;     // chance per robot and step that its wheels stall ...
    std::uint64_t stall_steps = 0;   // ... for this many steps
    double death_per_step = 0.0;     // chance per robot and step that it dies
  };

  RandomFaults(const Rates& rates, std::uint64_t seed) : rates_(rates), rng_(seed) {}

  bool drop(const IrMessage& m, BodyId receiver, std::uint64_t occurrence) override;
  FaceMask crosstalk(const IrMessage& m, BodyId receiver, FaceMask channels) override;
  bool lock_fails(BodyId body, Face face, BodyId partner) override;
  bool stalled(BodyId robot, std::uint64_t step) override;
  bool dead(BodyId robot, std::uint64_t step) override;

 private:
  bool happens(double chance);

  Rates rates_;
  std::mt19937_64 rng_;
  std::unordered_map<BodyId, std::uint64_t> stalled_until_;
};

}  // namespace morphcheck::sim
