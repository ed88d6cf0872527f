#pragma once
// Runs one check of the abstract protocol model, the way `morphcheck check`
// does, and keeps the model alive for inspecting counterexamples.

#include <memory>
#include <set>
#include <string>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::testing {

struct RunSpec {
  std::string shape = "B0";
  model::Strategy strategy = model::Strategy::MultipleEntries;
  model::Variant variant = model::Variant::Paper;
  model::Mutation mutation = model::Mutation::None;
  int free_robots = 1;
  std::string faults = "none";
  int threads = 1;
  std::uint64_t max_states = 0;
  checker::PropertyMask properties = properties::kAllSafety;
  bool jostling = true;
  model::WorldKind world = model::WorldKind::Exclusive;
  bool stalled_keep_cell = true;
  checker::StoreKind store = checker::StoreKind::automatic;
  std::size_t plain_store_bytes = 0;  // CheckDef::plain_store_bytes
  bool reduction = false;  // partial-order reduction (CheckDef::reduction)
  model::DockingGiveUp docking_give_up = model::kDefaultDockingGiveUp;
};

struct CheckRun {
  std::unique_ptr<model::AbstractModel> model;
  std::unique_ptr<checker::ProtocolSystem> system;
  checker::CheckResult result;

  const checker::PropertyOutcome& outcome(properties::PropertyId p) const {
    for (const auto& o : result.outcomes) if (o.property == static_cast<int>(p)) return o;
    throw std::logic_error("property not checked");
  }
  checker::Verdict verdict(properties::PropertyId p) const { return outcome(p).verdict; }
  bool all_hold() const {
    for (const auto& o : result.outcomes) if (o.verdict != checker::Verdict::Holds) return false;
    return result.exhausted;
  }
};

/// The instance a spec names (the model's half of it; the rest is the search's).
inline model::Instance instance_for(const RunSpec& spec) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(spec.shape).tree;
  inst.protocol = {spec.strategy, spec.variant, spec.mutation};
  inst.free_robots = spec.free_robots;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(spec.faults));
  inst.jostling = spec.jostling;
  inst.world = spec.world;
  inst.stalled_keep_cell = spec.stalled_keep_cell;
  inst.docking_give_up = spec.docking_give_up;
  return inst;
}

inline CheckRun run_check(const RunSpec& spec) {
  CheckRun run;
  run.model = std::make_unique<model::AbstractModel>(instance_for(spec));
  run.system = std::make_unique<checker::ProtocolSystem>(*run.model);
  checker::CheckDef def;
  def.properties = spec.properties;
  def.threads = spec.threads;
  def.max_states = spec.max_states;
  def.store = spec.store;
  def.plain_store_bytes = spec.plain_store_bytes;
  def.reduction = spec.reduction;
  run.result = checker::breadth_first_search(*run.system, def);
  return run;
}

/// The names of the properties the run found violated.
inline std::set<std::string> violated_names(const CheckRun& run) {
  std::set<std::string> out;
  for (const auto& o : run.result.outcomes) {
    if (o.verdict == checker::Verdict::Violated) {
      out.insert(std::string(properties::info(static_cast<properties::PropertyId>(o.property)).name));
    }
  }
  return out;
}

inline constexpr model::Strategy kSingle = model::Strategy::SingleEntry;
inline constexpr model::Strategy kMultiple = model::Strategy::MultipleEntries;
inline constexpr model::WorldKind kExclusive = model::WorldKind::Exclusive;
/// The world without bodies: the first checker's semantics, whose golden
/// counts and findings it reproduces exactly.
inline constexpr model::WorldKind kPermissive = model::WorldKind::Permissive;

}  // namespace morphcheck::testing
