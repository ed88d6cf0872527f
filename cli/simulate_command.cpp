// `morphcheck simulate`: the paper's experiment (section 5) on Box2D. A swarm
// of robots, each running the protocol core through its facade, assembles a
// shape from the power socket by either strategy, then disassembles, for
// --cycles cycles. Prints events with simulated times and a summary (text or
// JSON), writes SVG snapshots and an HTML animation on request.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_write.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "morphcheck/sim/snapshot.hpp"

namespace morphcheck::cli {

namespace {

using nlohmann::json;

// The simulation's JSON report; bump the version when a key changes meaning.
constexpr const char* kFormat = "morphcheck-simulation";
constexpr int kFormatVersion = 1;

struct SimulateOptions {
  std::string shape;
  std::string strategy = "multiple";
  std::string variant = "paper";
  std::string mutant = "none";
  int robots = 40;
  std::uint64_t seed = 1;
  int cycles = 1;
  double time_limit_s = 10800.0;
  std::string faults = "none";
  bool json = false;
  std::string svg_at;
  std::string svg_prefix = "snapshot";
  std::string animate;
};

std::string clock_text(double s) {
  const auto total = static_cast<long>(std::lround(s));
  if (total >= 3600) return fmt::format("{}h{:02}m{:02}s", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{}m{:02}s", total / 60, total % 60);
}

std::vector<double> parse_times(const std::string& text, double limit) {
  std::vector<double> times;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    std::size_t used = 0;
    double t = -1;
    try {
      t = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || word.empty() || !(t >= 0) || t > limit) {
      throw InputError(fmt::format("--svg-at: '{}' is not a time in seconds between 0 and the time limit ({})", word, limit));
    }
    times.push_back(t);
  }
  return times;
}

std::string event_text(const sim::ExperimentEvent& e, int size) {
  using K = sim::ExperimentEvent::Kind;
  std::string what;
  switch (e.kind) {
    case K::SeedChosen: what = fmt::format("seed chosen: robot {} docked onto the socket", e.robot); break;
    case K::RobotDocked: what = fmt::format("robot {} docked ({}/{})", e.robot, e.docked, size); break;
    case K::ShapeFinished: what = fmt::format("shape finished ({} robots)", e.docked); break;
    case K::DisassemblyStarted: what = "disassembly started"; break;
    case K::DisassemblyDone: what = "disassembly done"; break;
    case K::RobotDied: what = fmt::format("robot {} died", e.robot); break;
  }
  return fmt::format("[{:8.1f} s] cycle {}: {}", e.time_s, e.cycle, what);
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

void run(const SimulateOptions& o) {
  const auto strategy = model::parse_strategy(o.strategy);
  if (!strategy) throw InputError(fmt::format("unknown --strategy '{}': expected single or multiple", o.strategy));
  const auto variant = model::parse_variant(o.variant);
  if (!variant) throw InputError(fmt::format("unknown --variant '{}': expected paper or hardened", o.variant));
  const auto mutation = model::parse_mutation(o.mutant);
  if (!mutation) throw InputError(fmt::format("unknown --mutant '{}'", o.mutant));
  sim::ExperimentConfig config;
  config.protocol = {*strategy, *variant, *mutation};
  try {
    config.faults = model::faults_for(config.protocol, model::parse_faults(o.faults));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--faults: {}", e.what()));
  }
  const organisms::Shape shape = organisms::resolve_shape(o.shape);
  config.target = shape.tree;
  const int size = static_cast<int>(config.target.size());
  if (o.robots < size) {
    throw InputError(fmt::format("--robots {}: the shape needs {} robots", o.robots, size));
  }
  config.robots = o.robots;
  config.seed = o.seed;
  config.cycles = o.cycles;
  config.time_limit_s = o.time_limit_s;
  const std::vector<double> svg_times = o.svg_at.empty() ? std::vector<double>{} : parse_times(o.svg_at, o.time_limit_s);

  sim::Experiment experiment(config);
  const sim::World& world = experiment.world();
  // About 2,000 frames at most, so a long run's page stays a few MB.
  const auto total_steps = static_cast<std::uint64_t>(o.time_limit_s / config.def.control_period_s);
  std::unique_ptr<sim::AnimationRecorder> recorder;
  if (!o.animate.empty()) {
    recorder = std::make_unique<sim::AnimationRecorder>(std::max<std::uint64_t>(10, total_steps / 2000));
    recorder->capture(world);
  }
  if (!o.json) {
    std::cout << fmt::format("simulate: shape {} ({} robots, sequence '{}'), {} entries, {} variant, {} robots, seed {}, faults {}\n",
                             shape.name, size, config.target.sequence(), o.strategy, o.variant, o.robots, o.seed,
                             model::to_string(config.faults));
  }
  ProgressBar progress("simulate", static_cast<std::uint64_t>(o.time_limit_s), ProgressMode::Auto);
  std::size_t next_svg = 0;
  std::vector<std::string> svg_files;
  const auto wall_start = std::chrono::steady_clock::now();
  std::size_t printed = 0;
  do {
    if (recorder) recorder->capture(world);
    while (next_svg < svg_times.size() && world.time_s() + 1e-9 >= svg_times[next_svg]) {
      const std::string path = fmt::format("{}-{}.svg", o.svg_prefix, svg_times[next_svg]);
      write_file_atomically(path, sim::svg_snapshot(sim::take_snapshot(world)));
      svg_files.push_back(path);
      ++next_svg;
    }
    for (; printed < experiment.events().size(); ++printed) {
      if (!o.json) std::cout << event_text(experiment.events()[printed], size) << '\n' << std::flush;
    }
    if (world.steps() % 10 == 0) progress.update(static_cast<std::uint64_t>(world.time_s()));
  } while (experiment.step());
  for (; printed < experiment.events().size(); ++printed) {
    if (!o.json) std::cout << event_text(experiment.events()[printed], size) << '\n';
  }
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (recorder) {
    try {
      recorder->write_html(o.animate, fmt::format("morphcheck simulate {} {} seed {}", shape.name, o.strategy, o.seed));
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
  }
  const sim::ExperimentTotals totals = experiment.totals();
  bool all_finished = true;
  for (const sim::CycleResult& c : experiment.cycles()) all_finished = all_finished && c.finished_s.has_value();
  all_finished = all_finished && static_cast<int>(experiment.cycles().size()) == o.cycles;
  if (o.json) {
    json out;
    out["format"] = kFormat;
    out["version"] = kFormatVersion;
    out["config"] = {{"shape", shape.name}, {"sequence", config.target.sequence()}, {"shape_robots", size},
                     {"strategy", o.strategy}, {"variant", o.variant}, {"mutant", o.mutant},
                     {"robots", o.robots}, {"seed", o.seed}, {"cycles", o.cycles},
                     {"time_limit_s", o.time_limit_s}, {"faults", model::to_string(config.faults)}};
    json events = json::array();
    for (const auto& e : experiment.events()) {
      json j = {{"time_s", e.time_s}, {"cycle", e.cycle}, {"event", sim::event_name(e.kind)}, {"docked", e.docked}};
      if (e.robot != sim::kNoBody) j["robot"] = e.robot;
      events.push_back(j);
    }
    out["events"] = events;
    json cycles = json::array();
    for (const sim::CycleResult& c : experiment.cycles()) {
      cycles.push_back({{"cycle", c.cycle}, {"finished", c.finished_s.has_value()}, {"seed_s", optional_json(c.seed_s)},
                        {"first_dock_s", optional_json(c.first_dock_s)}, {"finished_s", optional_json(c.finished_s)},
                        {"completion_s", optional_json(c.completion_s())},
                        {"disassembled_s", optional_json(c.disassembled_s)}, {"dockings", c.dockings}});
    }
    out["cycles"] = cycles;
    out["all_finished"] = all_finished;
    out["totals"] = {{"dockings", totals.dockings}, {"expellings", totals.expellings}, {"recoveries", totals.recoveries}};
    out["simulated_s"] = world.time_s();
    out["trajectory_hash"] = fmt::format("{:016x}", world.trajectory_hash());
    out["svg"] = svg_files;
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << "summary\n";
    for (const sim::CycleResult& c : experiment.cycles()) {
      if (!c.seed_s) {
        std::cout << fmt::format("  cycle {}: no seed docked onto the socket within the time limit\n", c.cycle);
        continue;
      }
      std::string line = fmt::format("  cycle {}: seed at {:.1f} s", c.cycle, *c.seed_s);
      if (c.first_dock_s) line += fmt::format(", first dock {:.1f} s after the seed", *c.first_dock_s - *c.seed_s);
      if (c.completion_s()) {
        line += fmt::format(", completion {:.1f} s ({}) after the seed", *c.completion_s(), clock_text(*c.completion_s()));
      } else {
        line += fmt::format(", not finished within the time limit ({} of {} robots docked)", experiment.docked(), size);
      }
      std::cout << line << '\n';
    }
    std::cout << fmt::format("  dockings {}, expellings {}, recoveries {}\n", totals.dockings, totals.expellings,
                             totals.recoveries);
    std::cout << fmt::format("  simulated {:.1f} s in {:.2f} s of wall time ({:.0f}x real time)\n", world.time_s(), wall_s,
                             wall_s > 0 ? world.time_s() / wall_s : 0.0);
  }
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run the paper's experiment in Box2D: a swarm assembles SHAPE from the socket");
  cmd->add_option("--shape", options->shape, "Shape: a library name (organism2, snake, ...), a sequence or a file")->required();
  cmd->add_option("--strategy", options->strategy, "single or multiple (entries)")->capture_default_str();
  cmd->add_option("--variant", options->variant, "paper or hardened")->capture_default_str();
  cmd->add_option("--mutant", options->mutant, "A planted bug in the protocol core (as check --mutant)")->capture_default_str();
  cmd->add_option("--robots", options->robots, "Robots in the arena")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--seed", options->seed, "Random seed: the same seed gives the same run")->capture_default_str();
  cmd->add_option("--cycles", options->cycles, "Assemble and disassemble this many times")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--time-limit", options->time_limit_s, "Simulated seconds at most, over all cycles")
      ->check(CLI::Range(1.0, 1e6))->capture_default_str();
  cmd->add_option("--faults", options->faults, "Fault words as for check (rates: docs/simulation.md)")->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON object (format morphcheck-simulation) instead of text");
  cmd->add_option("--svg-at", options->svg_at, "Write SVG snapshots at these simulated times (seconds, comma-separated)");
  cmd->add_option("--svg-prefix", options->svg_prefix, "Snapshot files are PREFIX-T.svg")->capture_default_str();
  cmd->add_option("--animate", options->animate, "Write a self-contained HTML page that plays the run");
  cmd->callback([options] { run(*options); });
}

namespace {
const CommandRegistration registration{60, register_simulate_command};
}

}  // namespace morphcheck::cli
