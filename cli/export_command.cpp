// `morphcheck export --promela FILE SHAPE [check's instance options]`:
// writes a Promela model of exactly the instance `check` explores, for
// SPIN (docs/promela.md): `--from rules` (the default) from the Z3 engine's
// transition system, `--from tables` tabulated from a search; and a side map that `import-trail` uses to read a
// SPIN counterexample back. `import-trail MAP SPIN_OUTPUT --trace FILE`
// turns the `spin -t` replay of a trail into a morphcheck-trace.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "atomic_write.hpp"
#include "bounded_read.hpp"
#include "commands.hpp"
#include "instance_options.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/model_limitation.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/promela/export.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_shape_file.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"

namespace morphcheck::cli {

namespace {

struct ExportOptions {
  std::string shape;
  std::string strategy = "multiple";
  InstanceOptions instance;
  std::string properties = "all";
  std::string promela_file;
  std::string map_file;
  std::string from = "rules";  // rules: the Z3 engine's transition system; tables: tabulated from a search
  std::uint64_t max_states = 2'000'000;
  bool no_socket = false;
  bool no_jostling = false;
  bool stalled_leave_cell = false;
};

nlohmann::ordered_json options_json(const ExportOptions& o) {
  return {{"shape", o.shape},          {"strategy", o.strategy},         {"variant", o.instance.variant},
          {"mutant", o.instance.mutant}, {"free_robots", o.instance.free_robots}, {"faults", o.instance.faults},
          {"properties", o.properties}, {"world", o.instance.world},    {"stalled_leave_cell", o.stalled_leave_cell},
          {"no_socket", o.no_socket},   {"no_jostling", o.no_jostling}, {"from", o.from},
          {"docking_give_up", o.instance.docking_give_up}};
}

/// The model of an instance from the options (shared with import-trail, which reads them back from the map).
struct Built {
  organisms::Shape shape;
  std::unique_ptr<model::AbstractModel> model;
  std::unique_ptr<checker::ProtocolSystem> system;
  properties::PropertyMask properties = 0;
};

Built build(ExportOptions o) {
  Built b{organisms::resolve_shape(o.shape), nullptr, nullptr, 0};
  const auto strategy = model::parse_strategy(o.strategy);
  if (!strategy) throw InputError(fmt::format("unknown --strategy '{}': expected single or multiple", o.strategy));
  try {
    b.properties = properties::parse_property_list(o.properties);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--property: {} (the export covers the safety properties and no-deadlock)", e.what()));
  }
  o.instance.socket = !o.no_socket;
  o.instance.jostling = !o.no_jostling;
  o.instance.stalled_keep_cell = !o.stalled_leave_cell;
  try {
    b.model = std::make_unique<model::AbstractModel>(build_instance(o.instance, b.shape.tree, *strategy));
  } catch (const model::ModelError& e) {
    throw InputError(e.what());
  }
  b.system = std::make_unique<checker::ProtocolSystem>(*b.model);
  return b;
}

std::string instance_text(const ExportOptions& o) {
  return fmt::format("{} --strategy {} --variant {} -k {} --faults {} --world {} --docking-give-up {}{}{}{} --mutant {} --property {}", o.shape,
                     o.strategy, o.instance.variant, o.instance.free_robots, o.instance.faults, o.instance.world,
                     o.instance.docking_give_up,
                     o.stalled_leave_cell ? " --stalled-leave-cell" : "", o.no_socket ? " --no-socket" : "",
                     o.no_jostling ? " --no-jostling" : "", o.instance.mutant, o.properties);
}

int run_export(const ExportOptions& o) {
  const std::string map_file = o.map_file.empty() ? o.promela_file + ".map.json" : o.map_file;
  refuse_overlapping_paths({{"SHAPE", o.shape}}, {{"--promela", o.promela_file}, {"--map", map_file}});
  const Built b = build(o);
  promela::ExportDef def;
  def.properties = b.properties;
  def.max_states = o.max_states;
  def.instance_text = instance_text(o);
  def.options_json = options_json(o).dump();
  promela::Export out;
  try {
    out = o.from == "tables" ? promela::export_promela(*b.system, def) : promela::export_promela_rules(*b.system, def);
  } catch (const promela::ExportError& e) {
    throw InputError(fmt::format("cannot export {}: {}", o.shape, e.what()));
  } catch (const model::ModelLimitation& e) {
    throw InputError(fmt::format("cannot export {}: {}", o.shape, e.what()));
  }
  try {
    write_file_atomically(o.promela_file, out.promela);
    if (map_file != "-") write_file_atomically(map_file, out.map_json);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", e.what());
    return kExitBadInput;
  }
  if (o.promela_file != "-" && o.from == "tables") {
    fmt::print("{}: {} states, {} transitions, {} guarded commands; map {}\n", o.promela_file, out.states, out.transitions,
               out.entries, map_file);
  } else if (o.promela_file != "-") {
    fmt::print("{}: {} guarded commands over {} variables ({} constant, left out), from the Z3 engine's rules at K = {}; map {}\n",
               o.promela_file, out.entries, out.variables, out.constants, o.instance.free_robots, map_file);
  }
  return kExitSuccess;
}

struct ImportOptions {
  std::string map_file;
  std::string spin_output;
  std::string trace_file;
};

int run_import(const ImportOptions& o) {
  refuse_overlapping_paths({{"MAP", o.map_file}, {"SPIN_OUTPUT", o.spin_output}}, {{"--trace", o.trace_file}});
  const std::string map_text = read_input_file(o.map_file, "map file", std::size_t{1} << 30);
  const std::string spin_text = read_input_file(o.spin_output, "SPIN output");
  nlohmann::json map;
  try {
    map = nlohmann::json::parse(map_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not JSON: {}", o.map_file, e.what()));
  }
  ExportOptions eo;
  try {
    const nlohmann::json& j = map.at("options");
    eo.shape = j.at("shape").get<std::string>();
    eo.strategy = j.at("strategy").get<std::string>();
    eo.instance.variant = j.at("variant").get<std::string>();
    eo.instance.mutant = j.at("mutant").get<std::string>();
    const nlohmann::json& k = j.at("free_robots");
    // Read whole: get<int> would take 4294967297 as 1.
    if (!k.is_number_unsigned() || k.get<std::uint64_t>() < 1 || k.get<std::uint64_t>() > 64) {
      throw InputError(fmt::format("{}: options/free_robots: expected a whole number from 1 to 64, got {}", o.map_file, k.dump()));
    }
    eo.instance.free_robots = static_cast<int>(k.get<std::uint64_t>());
    eo.instance.faults = j.at("faults").get<std::string>();
    eo.properties = j.at("properties").get<std::string>();
    eo.instance.world = j.at("world").get<std::string>();
    eo.stalled_leave_cell = j.at("stalled_leave_cell").get<bool>();
    eo.no_socket = j.at("no_socket").get<bool>();
    eo.no_jostling = j.at("no_jostling").get<bool>();
    // Maps written before the give-up was a rule of the model had none.
    eo.instance.docking_give_up = j.value("docking_give_up", std::string("off"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a morphcheck-promela-map (its options): {}", o.map_file, e.what()));
  }
  const Built b = build(eo);
  promela::ImportedTrail trail;
  try {
    trail = promela::import_trail(*b.system, map_text, spin_text, b.properties);
  } catch (const promela::ExportError& e) {
    throw InputError(fmt::format("{}: {}", o.spin_output, e.what()));
  }
  reports::Trace trace = reports::build_trace(*b.system, trail.path, trail.property, b.shape.name);
  reports::record_shape_file(trace, b.shape);
  try {
    write_file_atomically(o.trace_file, reports::trace_to_json(trace));
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", e.what());
    return kExitBadInput;
  }
  if (o.trace_file != "-") {
    fmt::print("{}: {} steps, {}: {}\n", o.trace_file, trail.path.length(), properties::info(trail.property).name, trace.violation);
  }
  return kExitSuccess;
}

}  // namespace

void register_export_command(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write a Promela model of one instance, for SPIN (docs/promela.md)");
  cmd->footer("Exit status: 0 written, 2 bad input or an instance the export cannot handle (--from rules: one the Z3 engine's "
             "encoding refuses; --from tables: one it cannot tabulate).");
  cmd->add_option("shape", opts->shape, "A library name, a .shape file or a symbol sequence")->required();
  cmd->add_option("--promela", opts->promela_file, "Write the Promela model to this file ('-': stdout)")->required()->check(non_empty());
  cmd->add_option("--map", opts->map_file, "Write the side map (for import-trail) here; default: the model's name + .map.json")
      ->check(non_empty());
  cmd->add_option("--strategy", opts->strategy, "single or multiple")->capture_default_str();
  cmd->add_option("--variant", opts->instance.variant, "Protocol variant: paper or hardened")->capture_default_str();
  cmd->add_option("--free-robots,-k", opts->instance.free_robots, "K, free robots roaming at once (1-8)")->capture_default_str();
  cmd->add_option("--faults", opts->instance.faults,
                  "Comma-separated: none, ir-loss, ir-loss:KIND, bus-loss, stall, dock-fail, crosstalk, death")
      ->capture_default_str()->check(comma_list());
  cmd->add_option("--property", opts->properties,
                  "Comma-separated: all, no-double-docking, no-overlap, lock-on-sender, shape-correct, beacon-discipline, "
                  "no-deadlock")
      ->capture_default_str()->check(comma_list());
  cmd->add_option("--world", opts->instance.world, "exclusive or permissive")->capture_default_str();
  cmd->add_flag("--stalled-leave-cell", opts->stalled_leave_cell, "As for check");
  cmd->add_flag("--no-socket", opts->no_socket, "No power socket north of the seed");
  cmd->add_flag("--no-jostling", opts->no_jostling, "As for check");
  cmd->add_option("--docking-give-up", opts->instance.docking_give_up, kDockingGiveUpHelp)->capture_default_str();
  cmd->add_option("--mutant", opts->instance.mutant, "Plant a known bug, as for check")->capture_default_str();
  cmd->add_option("--from", opts->from,
                  "rules: from the Z3 engine's transition system (nothing explored; refuses what that encoding refuses); "
                  "tables: tabulated from a search of the instance")
      ->capture_default_str()->check(CLI::IsMember({"rules", "tables"}));
  cmd->add_option("--max-states", opts->max_states, "Refuse instances with more states (--from tables explores the instance once)")
      ->capture_default_str()->check(unsigned_integer(1, UINT64_MAX));
  cmd->callback([opts] { set_exit_code(run_export(*opts)); });

  auto iopts = std::make_shared<ImportOptions>();
  CLI::App* imp = app.add_subcommand("import-trail", "Turn a SPIN counterexample of an exported model into a morphcheck-trace");
  imp->footer("SPIN_OUTPUT is what `spin -t MODEL.pml` prints. Exit status: 0 written, 2 bad input.");
  imp->add_option("map", iopts->map_file, "The map `export --promela` wrote")->required();
  imp->add_option("spin_output", iopts->spin_output, "The output of `spin -t` on the exported model")->required();
  imp->add_option("--trace", iopts->trace_file, "Write the morphcheck-trace JSON here ('-': stdout)")->required()->check(non_empty());
  imp->callback([iopts] { set_exit_code(run_import(*iopts)); });
}

namespace {
const CommandRegistration registration{45, register_export_command};
}

}  // namespace morphcheck::cli
