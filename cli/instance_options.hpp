#pragma once
// One instance of the abstract model from the options `check` and `sweep`
// share, so that a sweep checks exactly what `check` would.

#include <string>

#include "morphcheck/model/instance.hpp"
#include "morphcheck/model/strategy.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::cli {

struct InstanceOptions {
  std::string variant = "paper";
  std::string mutant = "none";
  int free_robots = 1;
  std::string faults = "none";
  bool socket = true;
  bool jostling = true;
  std::string world = "exclusive";  // bodies on the grid, or the permissive world without them (docs/model-semantics.md)
  bool stalled_keep_cell = true;    // exclusive world: a stalled robot keeps its cell until it has recovered
};

/// Throws InputError naming the bad option.
model::Instance build_instance(const InstanceOptions& o, const organisms::Tree& target, model::Strategy strategy);

}  // namespace morphcheck::cli
