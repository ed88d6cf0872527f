#pragma once
// The checker's --faults words (model::FaultSet) as rates for a simulated
// run. The checker asks "can this ever happen?"; a simulation needs "how
// often?". The rates are ours, chosen so that a fault strikes a few times in
// a 40-robot run without making assembly hopeless; docs/simulation.md lists them.
#include "morphcheck/model/faults.hpp"
#include "morphcheck/sim/random_faults.hpp"

namespace morphcheck::sim {

struct FaultRates {
  RandomFaults::Rates world;   // for the world's FaultInjector
  double bus_loss = 0.0;       // for the controllers' bus
  bool any_world = false;
};

inline constexpr double kIrLossRate = 0.1;          // per delivery of a lossy kind
inline constexpr double kCrosstalkRate = 0.05;      // per delivery
inline constexpr double kLockFailureRate = 0.2;     // per lock that would close
inline constexpr double kStallRate = 5e-4;          // per robot and control step (one stall per ~200 s)
inline constexpr std::uint64_t kStallSteps = 50;    // 5 s
inline constexpr double kDeathRate = 1e-6;          // per robot and control step (40 robots: one per ~40 min)
inline constexpr double kBusLossRate = 0.05;        // per bus message

FaultRates fault_rates(const model::FaultSet& faults);

}  // namespace morphcheck::sim
