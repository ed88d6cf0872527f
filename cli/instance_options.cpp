#include "instance_options.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "commands.hpp"
#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/model/world.hpp"

namespace morphcheck::cli {

const char* const kDockingGiveUpHelp =
    "The controller's stuck-docking give-up (a robot in Docking with no lock recovers): after-delivery (once its "
    "MSG-DockingReady can start no lock any more), any-time (at any moment in Docking), off (the paper's FSM)";

model::Instance build_instance(const InstanceOptions& o, const organisms::Tree& target, model::Strategy strategy) {
  model::Instance inst;
  inst.target = target;
  inst.protocol.strategy = strategy;
  const auto variant = model::parse_variant(o.variant);
  if (!variant) throw InputError(fmt::format("unknown --variant '{}': expected paper or hardened", o.variant));
  inst.protocol.variant = *variant;
  const auto mutant = model::parse_mutation(o.mutant);
  if (!mutant) {
    std::string names;
    for (const auto& n : model::mutation_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("unknown --mutant '{}': expected one of {}", o.mutant, names));
  }
  inst.protocol.mutation = *mutant;
  inst.free_robots = o.free_robots;
  try {
    inst.faults = model::faults_for(inst.protocol, model::parse_faults(o.faults));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--faults: {}", e.what()));
  }
  const auto world = model::parse_world(o.world);
  if (!world) throw InputError(fmt::format("unknown --world '{}': expected exclusive or permissive", o.world));
  inst.world = *world;
  inst.stalled_keep_cell = o.stalled_keep_cell;
  inst.grid.socket = o.socket;
  inst.jostling = o.jostling;
  const auto give_up = model::parse_docking_give_up(o.docking_give_up);
  if (!give_up) {
    throw InputError(fmt::format("unknown --docking-give-up '{}': expected after-delivery, any-time or off", o.docking_give_up));
  }
  inst.docking_give_up = *give_up;
  return inst;
}

}  // namespace morphcheck::cli
