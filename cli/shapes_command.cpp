// `morphcheck shapes --max-robots N`: the geometric verdicts over every tree
// of 1..N robots, as counts per size (and, with --list, shape by shape).

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "option_checks.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "progress.hpp"

namespace morphcheck::cli {

namespace {

using nlohmann::json;
using namespace morphcheck::organisms;

// Beyond this a sweep takes minutes to hours (n = 11 is 8.4 million trees).
constexpr std::size_t kMaxSweepRobots = 11;

struct ShapesOptions {
  std::size_t max_robots = 0;
  bool json = false;
  bool list = false;
  bool no_socket = false;
  ProgressMode progress = ProgressMode::Auto;
  bool quiet = false;
};

struct Tally {
  std::size_t robots = 0;
  std::uint64_t trees = 0;
  std::uint64_t embeddable = 0;
  std::uint64_t single_entry_open = 0;
  std::uint64_t multiple_entries_open = 0;
  std::uint64_t some_order_open = 0;
  std::uint64_t some_order_undecided = 0;  // search bound reached; counted in neither
};

json verdict_json(std::string_view sequence, const ShapeAnalysis& a) {
  return {{"sequence", sequence},
          {"embeddable", a.embeddable},
          {"single_entry_open", a.single_entry_open},
          {"multiple_entries_open", a.multiple_entries_open},
          {"some_order_open", a.some_order_open ? json(*a.some_order_open) : json(nullptr)}};
}

std::string flag(bool b) { return b ? "1" : "0"; }

void run(const ShapesOptions& options) {
  if (options.max_robots < 1 || options.max_robots > kMaxSweepRobots) {
    throw InputError(fmt::format("--max-robots must be between 1 and {}, got {}", kMaxSweepRobots, options.max_robots));
  }
  std::uint64_t total = 0;
  for (std::size_t n = 1; n <= options.max_robots; ++n) total += tree_count(n);
  ProgressBar progress("shapes", total, options.quiet ? ProgressMode::Never : options.progress);

  AnalysisOptions analysis_options;
  analysis_options.explain = false;  // verdicts only: the explanations cost a search per shape
  analysis_options.grid.socket = !options.no_socket;
  json all = json::array();
  std::vector<Tally> tallies;
  std::uint64_t done = 0;
  if (options.list && !options.json) {
    fmt::print("sequence\tembeddable\tsingle_entry_open\tmultiple_entries_open\tsome_order_open\n");
  }
  for (std::size_t n = 1; n <= options.max_robots; ++n) {
    Tally t;
    t.robots = n;
    json listed = json::array();
    for_each_tree(n, [&](const Tree& tree, std::string_view sequence) {
      const ShapeAnalysis a = analyse_shape(tree, analysis_options);
      ++t.trees;
      t.embeddable += a.embeddable;
      t.single_entry_open += a.single_entry_open;
      t.multiple_entries_open += a.multiple_entries_open;
      if (!a.some_order_open) {
        ++t.some_order_undecided;
      } else {
        t.some_order_open += *a.some_order_open;
      }
      if (options.list) {
        if (options.json) {
          listed.push_back(verdict_json(sequence, a));
        } else {
          fmt::print("{}\t{}\t{}\t{}\t{}\n", sequence.empty() ? "-" : sequence, flag(a.embeddable),
                     flag(a.single_entry_open), flag(a.multiple_entries_open),
                     a.some_order_open ? flag(*a.some_order_open) : "?");
        }
      }
      if ((++done & 1023) == 0) progress.update(done);
      return true;
    });
    if (options.json) {
      json row = {{"robots", t.robots},
                  {"trees", t.trees},
                  {"embeddable", t.embeddable},
                  {"single_entry_open", t.single_entry_open},
                  {"multiple_entries_open", t.multiple_entries_open},
                  {"some_order_open", t.some_order_open},
                  {"some_order_undecided", t.some_order_undecided}};
      if (options.list) row["shapes"] = std::move(listed);
      all.push_back(std::move(row));
    }
    tallies.push_back(t);
  }
  progress.finish();
  if (options.json) {
    std::cout << all.dump(2) << '\n';
    return;
  }
  if (options.list) fmt::print("\n");
  fmt::print("{:>6} {:>9} {:>10} {:>12} {:>16} {:>10}\n", "robots", "trees", "embeddable", "single-entry",
             "multiple-entries", "some-order");
  for (const Tally& t : tallies) {
    fmt::print("{:>6} {:>9} {:>10} {:>12} {:>16} {:>10}{}\n", t.robots, t.trees, t.embeddable, t.single_entry_open,
               t.multiple_entries_open, t.some_order_open,
               t.some_order_undecided ? fmt::format(" ({} undecided)", t.some_order_undecided) : "");
  }
}

const CommandRegistration registration{20, register_shapes_command};

}  // namespace

void register_shapes_command(CLI::App& app) {
  auto options = std::make_shared<ShapesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "shapes", "Geometric verdicts over every tree of 1..N robots: how many are embeddable and open in each order");
  cmd->add_option("--max-robots,-n", options->max_robots, fmt::format("Largest organism size (1..{})", kMaxSweepRobots))
      ->required()
      ->check(digits_only(fmt::format("a whole number from 1 to {}", kMaxSweepRobots)));  // CLI11 alone reads "-1" as 2^64 - 1
  cmd->add_flag("--json", options->json, "Print a JSON array, one object per size");
  cmd->add_flag("--list", options->list, "Also list every shape with its verdicts (tab-separated, or in the JSON)");
  cmd->add_flag("--no-socket", options->no_socket, "Leave out the power socket in front of the seed");
  const std::map<std::string, ProgressMode> modes{
      {"auto", ProgressMode::Auto}, {"always", ProgressMode::Always}, {"never", ProgressMode::Never}};
  cmd->add_option("--progress", options->progress,
                  "Progress bar on stderr after the first second: auto (when stderr is a terminal), always, never")
      ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case));
  cmd->add_flag("--quiet,-q", options->quiet, "No progress bar");
  cmd->callback([options] { run(*options); });
}

}  // namespace morphcheck::cli
