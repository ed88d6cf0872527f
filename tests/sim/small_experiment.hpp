#pragma once
// The small experiment several sim tests run: BB00 (three robots in a line)
// grown in a 3 m arena by 8 robots, so the few free robots find the
// organism soon.

#include <cstdint>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/experiment.hpp"

namespace morphcheck::sim {

inline ExperimentConfig small_experiment(model::Strategy strategy, std::uint64_t seed, double time_limit_s) {
  ExperimentConfig c;
  c.target = organisms::resolve_shape("BB00").tree;
  c.protocol.strategy = strategy;
  c.robots = 8;
  c.seed = seed;
  c.def.arena_side_m = 3.0;
  c.time_limit_s = time_limit_s;
  return c;
}

}  // namespace morphcheck::sim
