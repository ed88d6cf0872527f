#pragma once
// The instance the Promela trail and map harnesses read against: B0, one
// free robot, a lost MSG-DockingReady (it deadlocks in six steps: a short
// trail that reaches a violation), with both of its maps, built once.

#include <memory>
#include <string>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/promela/export.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::fuzz {

struct PromelaInstance {
  std::unique_ptr<model::AbstractModel> model;
  std::unique_ptr<checker::ProtocolSystem> system;
  properties::PropertyMask properties = properties::kAllSafety;
  std::string tables_map;  // morphcheck-promela-map
  std::string rules_map;   // morphcheck-promela-rules-map
};

inline const PromelaInstance& promela_instance() {
  static const PromelaInstance instance = [] {
    PromelaInstance p;
    model::Instance inst;
    inst.target = organisms::resolve_shape("B0").tree;
    inst.protocol = {model::Strategy::MultipleEntries, model::Variant::Paper, model::Mutation::None};
    inst.free_robots = 1;
    inst.faults = model::faults_for(inst.protocol, model::parse_faults("ir-loss:docking-ready"));
    p.model = std::make_unique<model::AbstractModel>(inst);
    p.system = std::make_unique<checker::ProtocolSystem>(*p.model);
    promela::ExportDef def;
    def.properties = p.properties;
    p.tables_map = promela::export_promela(*p.system, def).map_json;
    p.rules_map = promela::export_promela_rules(*p.system, def).map_json;
    return p;
  }();
  return instance;
}

/// Reads one trail; an ExportError is the reader's answer to bad input,
/// and its message must hold no control byte. Anything else escapes (and
/// libFuzzer reports it).
inline void read_trail(const std::string& map, const std::string& spin_output) {
  const PromelaInstance& p = promela_instance();
  try {
    const promela::ImportedTrail t = promela::import_trail(*p.system, map, spin_output, p.properties);
    if (t.path.states.size() != t.path.labels.size() + 1) __builtin_trap();
  } catch (const promela::ExportError& e) {
    for (const char c : std::string(e.what())) {
      if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();
    }
  }
}

}  // namespace morphcheck::fuzz
