// `morphcheck shape SHAPE`: everything the organisms library knows about one
// shape, as text, JSON or an SVG picture.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "atomic_write.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "morphcheck/organisms/ascii_drawing.hpp"
#include "morphcheck/organisms/assembly_order.hpp"
#include "morphcheck/organisms/node_lists.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "morphcheck/organisms/svg_drawing.hpp"

namespace morphcheck::cli {

namespace {

using nlohmann::json;
using namespace morphcheck::organisms;

struct ShapeOptions {
  std::string shape;
  bool json = false;
  std::string svg;                    // empty: no picture
  bool no_socket = false;
  bool synthesize_order = false;      // ask Z3 for an assembly order (assembly_order.hpp)
  std::string order_file;             // write the synthesized order here
};

// Display names are numbers in the paper; keep them numbers in JSON so that
// tools can compare them with the paper's lists directly.
json name_value(const Tree& tree, NodeId id) {
  const std::string name = tree.display_name(id);
  const bool numeric = !name.empty() && name.size() < 10 && name.find_first_not_of("0123456789") == std::string::npos &&
                       (name == "0" || name[0] != '0');
  if (numeric) return std::stol(name);
  return name;
}

json synthesis_json(const Tree& tree, const OrderSynthesis& s) {
  json order = json(nullptr);
  if (s.order) {
    order = json::array();
    for (NodeId id : *s.order) order.push_back(name_value(tree, id));
  }
  return {{"exists", s.order.has_value()}, {"order", order}, {"rounds", s.rounds}, {"lemmas", s.lemmas}};
}

std::string synthesis_text(const Tree& tree, const OrderSynthesis& s) {
  if (!s.embeddable) return "assembly order (Z3): none (the shape does not embed)\n";
  if (!s.order) {
    return fmt::format("assembly order (Z3): none exists: every parent-first order closes a site "
                       "(unsat after {} rounds, {} lemmas)\n", s.rounds, s.lemmas);
  }
  std::string names;
  for (NodeId id : *s.order) names += " " + tree.display_name(id);
  return fmt::format("assembly order (Z3):{} ({} rounds, {} lemmas)\n", names, s.rounds, s.lemmas);
}

json closure_json(const SiteClosure& c, const Tree& tree) {
  json blockers = json::array();
  for (NodeId id : c.blockers) blockers.push_back(name_value(tree, id));
  json docked = json::array();
  for (NodeId id : c.docked) docked.push_back(name_value(tree, id));
  return {{"robot", name_value(tree, c.child)},
          {"recruiter", name_value(tree, c.recruiter)},
          {"side", static_cast<int>(c.side)},
          {"site", {c.site.cell.x, c.site.cell.y}},
          {"approach", {c.site.approach.x, c.site.approach.y}},
          {"cause", cause_name(c.cause)},
          {"blockers", blockers},
          {"socket_blocks", c.socket_blocks},
          {"docked", docked},
          {"text", describe(c, tree)}};
}

json shape_json(const Shape& shape, const Layout& layout, const ShapeAnalysis& a) {
  const Tree& tree = shape.tree;
  const std::string sequence = tree.sequence();
  json out;
  out["format"] = "morphcheck-shape-report";  // versioned like every output format
  out["version"] = 1;
  out["name"] = shape.name;
  out["origin"] = shape.origin;
  out["source"] = shape.source;
  out["sequence"] = sequence;
  out["robots"] = tree.size();
  out["names"] = json::array();
  for (NodeId id = 0; id < tree.size(); ++id) out["names"].push_back(name_value(tree, id));
  out["embeddable"] = a.embeddable;
  out["sorted_node_list"] = json::array();
  for (NodeId id : sorted_node_list(tree)) out["sorted_node_list"].push_back(name_value(tree, id));
  out["recruitment_node_list"] = json::array();
  for (const Recruitment& r : recruitment_node_list(tree)) {
    out["recruitment_node_list"].push_back({name_value(tree, r.recruiter), static_cast<int>(r.side)});
  }
  const Branches b = branches(sequence);
  out["branches"] = json::object();
  for (Side side : kAllSides) {
    const auto& branch = b[static_cast<int>(side)];
    out["branches"][std::string(side_name(side))] = branch ? json(*branch) : json(nullptr);
  }
  out["handover"] = json::array();
  for (NodeId id = 1; id < tree.size(); ++id) {
    out["handover"].push_back({{"robot", name_value(tree, id)}, {"receives", tree.subtree_sequence(id)}});
  }
  out["socket"] = layout.options().socket ? json::array({kSocketCell.x, kSocketCell.y}) : json(nullptr);
  out["cells"] = json::array();
  for (NodeId id = 0; id < tree.size(); ++id) {
    const Placement& p = layout.placement(id);
    out["cells"].push_back(
        {{"robot", name_value(tree, id)}, {"x", p.cell.x}, {"y", p.cell.y}, {"heading", heading_name(p.heading)}});
  }
  out["collision"] = a.collision ? json(describe(*a.collision, tree)) : json(nullptr);
  out["single_entry_open"] = a.single_entry_open;
  out["multiple_entries_open"] = a.multiple_entries_open;
  out["some_order_open"] = a.some_order_open ? json(*a.some_order_open) : json(nullptr);
  out["single_entry_closure"] = a.single_entry_closure ? closure_json(*a.single_entry_closure, tree) : json(nullptr);
  out["multiple_entries_closure"] =
      a.multiple_entries_closure ? closure_json(*a.multiple_entries_closure, tree) : json(nullptr);
  return out;
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

void print_text(const Shape& shape, const Layout& layout, const ShapeAnalysis& a) {
  const Tree& tree = shape.tree;
  const std::string sequence = tree.sequence();
  fmt::print("shape {} ({})\n", shape.name.empty() ? "\"\"" : shape.name, shape.origin);
  // One source line per line, aligned under the first.
  std::istringstream source(shape.source);
  std::string prefix = "source: ";
  for (std::string line; std::getline(source, line); prefix = "        ") fmt::print("{}{}\n", prefix, line);
  fmt::print("sequence: {} ({} robot{})\n\n", sequence.empty() ? "(empty: the seed alone)" : sequence, tree.size(),
             tree.size() == 1 ? "" : "s");
  fmt::print("{}\n", draw_ascii(tree, layout));

  const Branches b = branches(sequence);
  fmt::print("branches:");
  for (Side side : kAllSides) {
    const auto& branch = b[static_cast<int>(side)];
    fmt::print(" {} {}", side_name(side), branch ? *branch : "-");
  }
  fmt::print("\nsortedNodeList:");
  for (NodeId id : sorted_node_list(tree)) fmt::print(" {}", tree.display_name(id));
  fmt::print("\nrecruitmentNodeList:");
  for (const Recruitment& r : recruitment_node_list(tree)) {
    fmt::print(" ({},{})", tree.display_name(r.recruiter), static_cast<int>(r.side));
  }
  fmt::print("\nhanded over (multiple entries):");
  for (NodeId id = 1; id < tree.size(); ++id) {
    const std::string s = tree.subtree_sequence(id);
    fmt::print(" {}:{}", tree.display_name(id), s.empty() ? "\"\"" : s);
  }
  fmt::print("\n\nembeddable: {}\n", yes_no(a.embeddable));
  if (a.collision) fmt::print("  {}\n", describe(*a.collision, tree));
  fmt::print("single entry (sortedNodeList order) keeps each site open: {}\n", yes_no(a.single_entry_open));
  if (a.single_entry_closure) fmt::print("  {}\n", describe(*a.single_entry_closure, tree));
  fmt::print("multiple entries (every parent-first order) keep each site open: {}\n",
             yes_no(a.multiple_entries_open));
  if (a.multiple_entries_closure) fmt::print("  {}\n", describe(*a.multiple_entries_closure, tree));
  fmt::print("some parent-first order keeps each site open: {}\n",
             a.some_order_open ? yes_no(*a.some_order_open)
                               : fmt::format("undecided (search stopped after {} sets)", a.downsets_explored));
}

void run(const ShapeOptions& options) {
  const Shape shape = resolve_shape(options.shape);
  AnalysisOptions analysis_options;
  analysis_options.grid.socket = !options.no_socket;
  const Layout layout(shape.tree, analysis_options.grid);
  const ShapeAnalysis analysis = analyse_shape(shape.tree, analysis_options);
  if (!options.order_file.empty() && !options.synthesize_order) throw InputError("--order-file needs --synthesize-order");
  std::optional<OrderSynthesis> synthesis;
  if (options.synthesize_order) synthesis = synthesize_order(shape.tree, analysis_options.grid);
  if (options.json) {
    json doc = shape_json(shape, layout, analysis);
    if (synthesis) doc["synthesized_order"] = synthesis_json(shape.tree, *synthesis);
    std::cout << doc.dump(2) << '\n';
  } else {
    print_text(shape, layout, analysis);
    if (synthesis) fmt::print("{}", synthesis_text(shape.tree, *synthesis));
  }
  if (!options.order_file.empty()) {
    std::cout.flush();
    if (!synthesis->order) {
      fmt::print(stderr, "morphcheck: error: no assembly order exists for this shape: nothing written to {}\n", options.order_file);
      set_exit_code(kExitFailure);
      return;
    }
    try {
      write_file_atomically(options.order_file, order_file_text(shape.tree, *synthesis->order));
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    if (!options.json && options.order_file != "-") fmt::print("order written to {}\n", options.order_file);
  }
  // The picture comes after the report, so that a file that cannot be
  // written costs an exit 2 but not what was printed (as check --trace).
  if (!options.svg.empty()) {
    SvgOptions svg;
    svg.title = fmt::format("{} ({})", shape.name, shape.tree.sequence());
    std::cout.flush();
    std::fflush(stdout);
    try {
      write_file_atomically(options.svg, draw_svg(shape.tree, layout, svg));
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    if (!options.json && options.svg != "-") fmt::print("\npicture written to {}\n", options.svg);
  }
}

const CommandRegistration registration{10, register_shape_command};

}  // namespace

void register_shape_command(CLI::App& app) {
  auto options = std::make_shared<ShapeOptions>();
  CLI::App* cmd = app.add_subcommand("shape", "Show a shape: grid, sequence, branches, node lists, geometric verdicts");
  cmd->add_option("SHAPE", options->shape,
                  "A library name (e.g. organism2), a .shape file, or a symbol sequence such as BB0R00")
      ->required();
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  cmd->add_option("--svg", options->svg, "Also write an SVG picture of the shape to this file ('-': stdout)")
      ->check(non_empty());
  cmd->add_flag("--no-socket", options->no_socket, "Leave out the power socket in front of the seed");
  cmd->add_flag("--synthesize-order", options->synthesize_order,
                "Ask Z3 for a parent-first assembly order that keeps every site open in turn, or prove none exists");
  cmd->add_option("--order-file", options->order_file,
                  "With --synthesize-order: write the order found to this file, for check --order ('-': stdout)")
      ->check(non_empty());
  cmd->callback([options] { run(*options); });
}

}  // namespace morphcheck::cli
