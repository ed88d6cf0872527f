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
#include "interrupt.hpp"
#include "option_checks.hpp"
#include "progress.hpp"
#include "simulate_conformance.hpp"
#include "simulate_physical.hpp"
#include "simulate_shapes.hpp"
#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/conformance.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "morphcheck/sim/physical_monitor.hpp"
#include "morphcheck/sim/snapshot.hpp"

namespace morphcheck::cli {

namespace {

using nlohmann::json;

// The simulation's JSON report; bump the version when a key changes meaning.
constexpr const char* kFormat = "morphcheck-simulation";
constexpr int kFormatVersion = 2;  // 2: the physical monitors (key `physical`)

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
  bool conformance = false;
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

std::string event_text(const sim::ExperimentEvent& e, const sim::Experiment& x, const SimulateShapes& shapes) {
  using K = sim::ExperimentEvent::Kind;
  const organisms::Shape& shape = shapes.shapes[static_cast<std::size_t>(x.cycles()[static_cast<std::size_t>(e.cycle - 1)].shape)];
  const auto size = shape.tree.size();
  std::string what;
  switch (e.kind) {
    case K::SeedChosen:
      what = fmt::format("seed chosen: robot {} docked onto the socket", e.robot);
      if (shapes.random) what += fmt::format("; it chose {} ({} robots)", shape.name, size);
      break;
    case K::RobotDocked: what = fmt::format("robot {} docked ({}/{})", e.robot, e.docked, size); break;
    case K::ShapeFinished: what = fmt::format("shape finished: {} ({} robots)", shape.name, e.docked); break;
    case K::DisassemblyStarted: what = "disassembly started"; break;
    case K::RobotUndocked: what = fmt::format("robot {} undocked ({} left in the organism)", e.robot, e.docked); break;
    case K::DisassemblyDone: what = "disassembly done"; break;
    case K::RobotDied: what = fmt::format("robot {} died", e.robot); break;
  }
  return fmt::format("[{:8.1f} s] cycle {}: {}", e.time_s, e.cycle, what);
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

/// The first `most` names of the set, then "...".
std::string shape_names(const SimulateShapes& shapes, std::size_t most) {
  std::string out;
  for (std::size_t i = 0; i < shapes.shapes.size() && i < most; ++i) out += (i ? ", " : "") + shapes.shapes[i].name;
  if (shapes.shapes.size() > most) out += ", ...";
  return out;
}

/// The page opens on the last shape finished (else on the end), and says
/// how many finished.
sim::AnimationSummary simulate_page_summary(const sim::Experiment& experiment) {
  sim::AnimationSummary s;
  int finished = 0;
  for (const sim::ExperimentEvent& e : experiment.events()) {
    if (e.kind != sim::ExperimentEvent::Kind::ShapeFinished) continue;
    ++finished;
    s.focus_s = e.time_s;
    s.focus_label = fmt::format("cycle {}: the shape finished, {} robots docked", e.cycle, e.docked);
  }
  s.outcome = fmt::format("{} shape{} finished", finished, finished == 1 ? "" : "s");
  return s;
}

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
  if (config.faults.jostle) {
    throw InputError("--faults: 'jostle' is a fault of the abstract model only (a competitor knocking a robot out of the "
                     "docking position, which Box2D has not shown); the simulation knocks robots about by physics alone: "
                     "use 'stall' for injected stalls");
  }
  const SimulateShapes shapes = resolve_simulate_shapes(o.shape, *strategy);
  config.target = shapes.shapes.front().tree;
  if (shapes.random) {
    for (const organisms::Shape& s : shapes.shapes) config.shapes.push_back(s.tree);
  }
  const auto largest = static_cast<int>(shapes.largest());
  if (o.robots < largest) {
    throw InputError(fmt::format("--robots {}: the {} needs {} robots", o.robots, shapes.random ? "largest shape" : "shape",
                                 largest));
  }
  config.robots = o.robots;
  config.seed = o.seed;
  config.cycles = o.cycles;
  config.time_limit_s = o.time_limit_s;
  const std::vector<double> svg_times = o.svg_at.empty() ? std::vector<double>{} : parse_times(o.svg_at, o.time_limit_s);

  sim::Experiment experiment(config);
  const sim::World& world = experiment.world();
  std::unique_ptr<sim::ConformanceMonitor> monitor;
  if (o.conformance) monitor = std::make_unique<sim::ConformanceMonitor>(experiment);
  // Every run: where the exclusive world makes them true by construction, they are checked here.
  sim::PhysicalMonitor physical(experiment);
  // One frame a simulated second, whatever --time-limit (docs/simulation.md, "Pictures").
  std::unique_ptr<sim::AnimationRecorder> recorder;
  if (!o.animate.empty()) {
    recorder = std::make_unique<sim::AnimationRecorder>(
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(1.0 / config.def.control_period_s))));
    recorder->capture(world);
  }
  if (!o.json) {
    std::string what;
    if (shapes.random) {
      what = fmt::format("each cycle one of {} shapes at random ({})", shapes.shapes.size(), shape_names(shapes, 8));
    } else {
      const organisms::Shape& shape = shapes.shapes.front();
      what = fmt::format("shape {} ({} robots, sequence '{}')", shape.name, shape.tree.size(), shape.tree.sequence());
    }
    std::cout << fmt::format("simulate: {}, {} entries, {} variant, {} robots, seed {}, faults {}\n", what, o.strategy,
                             o.variant, o.robots, o.seed, model::to_string(config.faults));
  }
  ProgressBar progress("simulate", static_cast<std::uint64_t>(o.time_limit_s), ProgressMode::Auto);
  std::size_t next_svg = 0;
  std::vector<std::string> svg_files;
  const auto wall_start = std::chrono::steady_clock::now();
  std::size_t printed = 0;
  // A signal ends the run where it is: what was simulated is still reported (exit 3).
  const InterruptGuard interrupt;
  bool interrupted = false;
  do {
    physical.observe();
    if (monitor) monitor->observe();
    if (recorder) recorder->capture(world);
    while (next_svg < svg_times.size() && world.time_s() + 1e-9 >= svg_times[next_svg]) {
      const std::string path = fmt::format("{}-{}.svg", o.svg_prefix, svg_times[next_svg]);
      write_file_atomically(path, sim::svg_snapshot(sim::take_snapshot(world)));
      svg_files.push_back(path);
      ++next_svg;
    }
    for (; printed < experiment.events().size(); ++printed) {
      if (!o.json) std::cout << event_text(experiment.events()[printed], experiment, shapes) << '\n' << std::flush;
    }
    if (world.steps() % 10 == 0) progress.update(static_cast<std::uint64_t>(world.time_s()));
    interrupted = InterruptGuard::flag()->load();
  } while (!interrupted && experiment.step());
  physical.observe();
  if (monitor) monitor->observe();
  const sim::ConformanceReport* conformance = monitor ? &monitor->finish() : nullptr;
  for (; printed < experiment.events().size(); ++printed) {
    if (!o.json) std::cout << event_text(experiment.events()[printed], experiment, shapes) << '\n';
  }
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (recorder) {
    recorder->set_summary(simulate_page_summary(experiment));
    try {
      write_file_atomically(o.animate, recorder->html(fmt::format("morphcheck simulate {} {} seed {}", o.shape, o.strategy, o.seed)));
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
    const organisms::Shape& first = shapes.shapes.front();
    json shape_set = json::array();
    for (const organisms::Shape& s : shapes.shapes) {
      shape_set.push_back({{"name", s.name}, {"sequence", s.tree.sequence()}, {"robots", s.tree.size()}});
    }
    out["config"] = {{"shape", shapes.random ? o.shape : first.name},
                     {"sequence", shapes.random ? json(nullptr) : json(first.tree.sequence())},
                     {"shape_robots", shapes.random ? json(nullptr) : json(first.tree.size())},
                     {"random_shapes", shapes.random}, {"shapes", shape_set},
                     {"strategy", o.strategy}, {"variant", o.variant}, {"mutant", o.mutant},
                     {"robots", o.robots}, {"seed", o.seed}, {"cycles", o.cycles},
                     {"time_limit_s", o.time_limit_s}, {"faults", model::to_string(config.faults)}};
    json events = json::array();
    for (const auto& e : experiment.events()) {
      json j = {{"time_s", e.time_s}, {"cycle", e.cycle}, {"event", sim::event_name(e.kind)}, {"docked", e.docked}};
      if (e.robot != sim::kNoBody) j["robot"] = e.robot;
      if (e.shape >= 0) j["shape"] = shapes.shapes[static_cast<std::size_t>(e.shape)].name;
      events.push_back(j);
    }
    out["events"] = events;
    json cycles = json::array();
    for (const sim::CycleResult& c : experiment.cycles()) {
      const organisms::Shape& s = shapes.shapes[static_cast<std::size_t>(c.shape)];
      cycles.push_back({{"cycle", c.cycle}, {"shape", s.name}, {"sequence", s.tree.sequence()},
                        {"shape_robots", s.tree.size()}, {"finished", c.finished_s.has_value()},
                        {"seed_s", optional_json(c.seed_s)},
                        {"first_dock_s", optional_json(c.first_dock_s)}, {"finished_s", optional_json(c.finished_s)},
                        {"completion_s", optional_json(c.completion_s())},
                        {"disassembled_s", optional_json(c.disassembled_s)}, {"dockings", c.dockings},
                        {"undockings", c.undockings}, {"premature_undockings", c.premature_undockings}});
    }
    out["cycles"] = cycles;
    out["all_finished"] = all_finished;
    out["totals"] = {{"dockings", totals.dockings},       {"expellings", totals.expellings},
                     {"recoveries", totals.recoveries},   {"undockings", totals.undockings},
                     {"undocked_heard", totals.undocked_heard}, {"children_lost", totals.children_lost}};
    out["simulated_s"] = world.time_s();
    out["trajectory_hash"] = fmt::format("{:016x}", world.trajectory_hash());
    out["svg"] = svg_files;
    out["interrupted"] = interrupted;
    out["physical"] = physical_json(physical);
    if (conformance) out["conformance"] = conformance_json(*conformance);
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << "summary\n";
    for (const sim::CycleResult& c : experiment.cycles()) {
      const organisms::Shape& s = shapes.shapes[static_cast<std::size_t>(c.shape)];
      const auto size = s.tree.size();
      const std::string cycle = shapes.random ? fmt::format("cycle {} ({}, {} robots)", c.cycle, s.name, size)
                                              : fmt::format("cycle {}", c.cycle);
      if (!c.seed_s) {
        std::cout << fmt::format("  {}: no seed docked onto the socket within the time limit\n", cycle);
        continue;
      }
      std::string line = fmt::format("  {}: seed at {:.1f} s", cycle, *c.seed_s);
      if (c.first_dock_s) line += fmt::format(", first dock {:.1f} s after the seed", *c.first_dock_s - *c.seed_s);
      if (c.completion_s()) {
        line += fmt::format(", completion {:.1f} s ({}) after the seed", *c.completion_s(), clock_text(*c.completion_s()));
      } else {
        line += fmt::format(", not finished within the time limit ({} of {} robots docked)", experiment.docked(), size);
      }
      std::cout << line << '\n';
    }
    std::cout << fmt::format("  dockings {}, expellings {}, recoveries {}, undockings {} (faces freed by MSG-UnDocked: {}{})\n",
                             totals.dockings, totals.expellings, totals.recoveries, totals.undockings,
                             totals.undocked_heard,
                             totals.children_lost ? fmt::format(", by T_u: {}", totals.children_lost) : std::string());
    std::cout << fmt::format("  simulated {:.1f} s in {:.2f} s of wall time ({:.0f}x real time)\n", world.time_s(), wall_s,
                             wall_s > 0 ? world.time_s() / wall_s : 0.0);
    print_physical(physical, std::cout);
    if (conformance) print_conformance(*conformance, std::cout);
    if (interrupted) std::cout << fmt::format("  interrupted at {:.1f} s: the run is incomplete\n", world.time_s());
  }
  // A missing step is a finding even in an interrupted run; otherwise an
  // interrupted run is incomplete.
  if (conformance) set_exit_code(conformance_exit_code(*conformance));
  if (physical_exit_code(physical) != kExitSuccess) set_exit_code(physical_exit_code(physical));
  if (interrupted && exit_code() != 1) set_exit_code(kExitIncomplete);
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run the paper's experiment in Box2D: a swarm assembles SHAPE from the socket");
  cmd->add_option("--shape", options->shape,
                  "Shape: a library name (organism2, snake, ...), a sequence or a file, the same every cycle; or "
                  "S1,S2,... / random (the library) / random:N (every tree of 2..N robots): each cycle's seed "
                  "chooses one at random (those the strategy can grow)")
      ->required();
  cmd->add_option("--strategy", options->strategy, "single or multiple (entries)")->capture_default_str();
  cmd->add_option("--variant", options->variant, "paper or hardened")->capture_default_str();
  cmd->add_option("--mutant", options->mutant, "A planted bug in the protocol core (as check --mutant)")->capture_default_str();
  cmd->add_option("--robots", options->robots, "Robots in the arena")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--seed", options->seed, "Random seed: the same seed gives the same run")->capture_default_str()
      ->check(unsigned_integer(0, UINT64_MAX));
  cmd->add_option("--cycles", options->cycles, "Assemble and disassemble this many times")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--time-limit", options->time_limit_s, "Simulated seconds at most, over all cycles")
      ->check(seconds(1e6, 1))->capture_default_str();
  cmd->add_option("--faults", options->faults, "Fault words as for check (rates: docs/simulation.md)")->capture_default_str()
      ->check(comma_list());
  cmd->add_flag("--json", options->json, "Print one JSON object (format morphcheck-simulation) instead of text");
  cmd->add_option("--svg-at", options->svg_at, "Write SVG snapshots at these simulated times (seconds, comma-separated)")
      ->check(comma_list());
  cmd->add_option("--svg-prefix", options->svg_prefix, "Snapshot files are PREFIX-T.svg")->capture_default_str()->check(non_empty());
  cmd->add_option("--animate", options->animate, "Write a self-contained HTML page that plays the run")->check(non_empty());
  cmd->add_flag("--conformance", options->conformance,
                "Check that every change of the run's abstract state is a path of the abstract model; report the "
                "rules physics took and every step the model lacks (exit 1 when one is missing, 3 when part of the "
                "run could not be checked)");
  cmd->callback([options] { run(*options); });
}

namespace {
const CommandRegistration registration{60, register_simulate_command};
}

}  // namespace morphcheck::cli
