// `morphcheck check SHAPE`: explores every interleaving of the abstract
// protocol model and decides the safety properties; the exit code is the
// verdict (0 all hold, 1 a violation, 3 incomplete, 2 bad input).

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "any_k_check.hpp"
#include "check_output.hpp"
#include "bounded_read.hpp"
#include "commands.hpp"
#include "instance_options.hpp"
#include "interrupt.hpp"
#include "liveness_options.hpp"
#include "morphcheck/checker/any_k.hpp"
#include "morphcheck/checker/bfs.hpp"
#include "check_combined.hpp"
#include "check_z3.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symmetry.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/assembly_order.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/check_report.hpp"
#include "morphcheck/reports/liveness_report.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_shape_file.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "replay_option.hpp"
#include "run_watchdog.hpp"
#include "size_option.hpp"

namespace morphcheck::cli {

namespace {

struct CheckOptions {
  std::string shape;
  std::string strategy = "multiple";
  std::string variant = "paper";
  std::string mutant = "none";
  std::string free_robots = "1";  // a K, or "any" (any_k_check.hpp)
  int cap = 0;                    // --cap, any K only; 0: not given
  int max_k = 0;                  // --max-k, any K only; 0: not given
  std::string order_file;         // --order: an assembly order for single entry (organisms/assembly_order.hpp)
  std::string faults = "none";
  std::string properties = "all";
  int threads = 0;
  bool json = false;
  std::string trace_file;
  bool print_trace = false;
  std::uint64_t max_states = 0;
  std::string max_memory;
  std::string store = "auto";  // --store: the visited set's layout
  double time_limit = 0;
  bool quiet = false;
  bool no_socket = false;
  bool no_jostling = false;
  std::string fairness = "weak";
  std::string world = "exclusive";
  bool stalled_leave_cell = false;
  std::string docking_give_up = std::string(model::to_string(model::kDefaultDockingGiveUp));
  bool replay = false;   // replay each counterexample in Box2D (replay_option.hpp)
  std::string engine = "explicit";  // or z3 (check_z3.hpp)
  int depth = 0;                     // --engine z3: BMC to this depth; 0: prove for all K
  std::optional<std::size_t> seed_states;  // --engine z3, all K: the seeds' budget (check_z3.hpp)
  std::optional<int> explicit_k;           // --engine z3, all K: the explicit search of what stays undecided
  std::string reduction = "none";    // or por: partial-order reduction; or symmetry: the mirror quotient (docs/checker.md)
};

model::Instance make_instance(const CheckOptions& o, const organisms::Shape& shape, model::Strategy strategy) {
  // The same instance `sweep` builds (instance_options.hpp).
  const std::optional<int> k = parse_free_robots(o.free_robots);
  model::Instance inst = build_instance({o.variant, o.mutant, k.value_or(1), o.faults, !o.no_socket, !o.no_jostling, o.world, !o.stalled_leave_cell,
                                         o.docking_give_up},
                                        shape.tree, strategy);
  if (!o.order_file.empty()) {
    try {
      inst.order = organisms::parse_order_file(read_input_file(o.order_file, "order file"), o.order_file, shape.tree);
    } catch (const organisms::OrderFileError& e) {
      throw InputError(e.what());
    }
  }
  return inst;
}

void print_progress(const checker::Progress& p) {
  static const bool tty = isatty(fileno(stderr)) != 0;
  const double rate = p.seconds > 0 ? static_cast<double>(p.states) / p.seconds : 0.0;
  fmt::print(stderr, "{}{} states, {} transitions, queue {}, depth {}, {:.0f} states/s, {:.1f} MiB{}", tty ? "\r" : "",
             p.states, p.transitions, p.queue, p.depth, rate, static_cast<double>(p.memory_bytes) / (1 << 20),
             tty ? "   " : "\n");
  std::fflush(stderr);
}

int run_check(const CheckOptions& o) {
  const organisms::Shape shape = organisms::resolve_shape(o.shape);
  std::vector<model::Strategy> strategies;
  if (o.strategy == "both") {
    strategies = {model::Strategy::SingleEntry, model::Strategy::MultipleEntries};
  } else if (const auto s = model::parse_strategy(o.strategy)) {
    strategies = {*s};
  } else {
    throw InputError(fmt::format("unknown --strategy '{}': expected single, multiple or both", o.strategy));
  }
  checker::CheckDef def = checker::default_check_def();
  // always-assemblable and eventually-assembled go to the liveness engine (liveness_options.hpp).
  const LivenessSelection liveness = split_liveness(o.properties, o.fairness);
  try {
    def.properties = safety_mask(liveness);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--property: {}", e.what()));
  }
  def.max_states = o.max_states;
  // With no --max-memory, most of the memory available now (run_watchdog.hpp),
  // kept by every engine like a given limit, so that no run is killed.
  def.max_memory_bytes = o.max_memory.empty() ? default_memory_limit() : parse_size(o.max_memory, "--max-memory");
  def.threads = o.threads;
  def.store = o.store == "plain"     ? checker::StoreKind::plain
              : o.store == "compact" ? checker::StoreKind::compact
                                     : checker::StoreKind::automatic;
  def.want_traces = true;
  const bool tty = isatty(fileno(stderr)) != 0;
  if (!o.quiet) def.on_progress = print_progress;

  // Ctrl-C stops the search like a limit (interrupt.hpp).
  const InterruptGuard interrupt;
  // The limits of the whole run, for every engine (run_watchdog.hpp).
  const RunWatchdog watchdog(InterruptGuard::flag(), o.time_limit, def.max_memory_bytes);
  def.stop = watchdog.flag();
  const bool any_k = !parse_free_robots(o.free_robots).has_value();
  if (!o.order_file.empty() && (strategies.size() != 1 || strategies.front() != model::Strategy::SingleEntry)) {
    throw InputError("--order sets the single-entry strategy's assembly order: it needs --strategy single");
  }
  // A trace records no order, so `trace` could not check it against its model.
  if (!o.order_file.empty() && !o.trace_file.empty()) throw InputError("--trace cannot record an --order (use --print-trace)");
  if (!any_k && (o.cap != 0 || o.max_k != 0)) throw InputError("--cap and --max-k need --free-robots any");
  refuse_overlapping_paths({{"SHAPE", o.shape}, {"--order", o.order_file}}, {{"--trace", o.trace_file}});
  if (any_k && o.engine == "z3") {
    throw InputError("--free-robots any is the explicit engine's answer for every K; --engine z3 gives its own "
                     "(without --depth it proves for every K): choose one");
  }
  if (any_k && o.engine == "combined") {
    throw InputError("--engine combined searches one K explicitly beside Z3's proof for every K: give -k N, not 'any'");
  }
  if (o.depth > 0 && o.engine != "z3") throw InputError("--depth is --engine z3's bounded model checking: it needs --engine z3");
  if (o.seed_states && !((o.engine == "z3" && o.depth == 0) || o.engine == "combined")) {
    throw InputError("--seed-states sets the seeds of the proof for every K: it needs --engine z3 without --depth, "
                     "or --engine combined");
  }
  if (o.explicit_k && (o.engine != "z3" || o.depth > 0)) {
    throw InputError("--explicit-k sets how far --engine z3 searches explicitly what its proof for every K leaves "
                     "undecided: it needs --engine z3 without --depth");
  }
  if (o.reduction == "por") {
    // The reduction preserves the safety properties only (docs/checker.md).
    if (liveness.any()) {
      throw InputError("--reduction por preserves the safety properties only, not always-assemblable or eventually-assembled "
                       "(a reduced graph can drop the paths they are about): use --reduction none for those");
    }
    if (any_k) throw InputError("--reduction por is for a concrete K, not --free-robots any");
    if (o.engine != "explicit") throw InputError(fmt::format("--reduction por is the explicit engine's: it cannot be used with --engine {}", o.engine));
    def.reduction = true;
  }
  if (o.reduction == "symmetry") {
    // The quotient is searched by the breadth-first engine, safety properties only (docs/checker.md).
    if (liveness.any()) {
      throw InputError("--reduction symmetry decides the safety properties only: the liveness engine does not search the "
                       "quotient yet; use --reduction none for always-assemblable or eventually-assembled");
    }
    if (any_k) throw InputError("--reduction symmetry is for a concrete K, not --free-robots any");
    if (o.engine != "explicit") throw InputError(fmt::format("--reduction symmetry is the explicit engine's: it cannot be used with --engine {}", o.engine));
  }
  if (any_k && o.replay) throw InputError("--replay replays concrete counterexamples: it cannot be used with --free-robots any");
  if (any_k) {
    if (liveness.any()) throw InputError("--free-robots any decides the safety properties only, not always-assemblable or eventually-assembled");
    const int cap = o.cap != 0 ? o.cap : checker::kDefaultFreeCap;
    if (o.max_k != 0 && o.max_k < cap) throw InputError(fmt::format("--max-k {} is below the cap {}: no concrete K would check a violation", o.max_k, cap));
    std::vector<model::Instance> instances;
    for (model::Strategy strategy : strategies) instances.push_back(make_instance(o, shape, strategy));
    def.time_limit_seconds = o.time_limit;
    return run_any_k_check(shape, instances, def, {o.cap, o.max_k, o.json, o.print_trace, o.trace_file, &watchdog});
  }
  // One deadline for the whole run: --strategy both shares it.
  const auto run_start = std::chrono::steady_clock::now();

  int code = 0;
  std::vector<std::string> json_docs;
  // The trace is written after every report is printed, so that a file that
  // cannot be written never costs the verdicts (issue 10, item 2).
  std::optional<std::string> trace_json;
  std::string trace_property;
  // One tally per strategy: each JSON document carries its own rate.
  std::vector<std::unique_ptr<ReplayTally>> replays;
  for (model::Strategy strategy : strategies) {
    if (o.time_limit > 0) {
      const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
      // Never 0, which would mean no limit: an exhausted budget stops at the first chunk.
      def.time_limit_seconds = std::max(o.time_limit - used, 1e-9);
    }
    std::unique_ptr<model::AbstractModel> model;
    try {
      model = std::make_unique<model::AbstractModel>(make_instance(o, shape, strategy));
    } catch (const model::ModelError& e) {
      throw InputError(e.what());
    }
    // --engine z3 (check_z3.hpp): its traces are states of the explicit model at their K.
    std::optional<Z3Run> z3_run;
    if (o.engine == "z3") {
      Z3Options z3;
      z3.depth = o.depth;
      z3.time_limit = o.time_limit;
      if (o.seed_states) z3.seed_states = *o.seed_states;
      if (o.explicit_k) z3.explicit_k = *o.explicit_k;
      z3.explicit_search = def;
      z3_run = run_z3(*model, def.properties, z3, liveness.any(), def.stop);
    }
    // --engine combined (check_combined.hpp): the search at this K beside the proof for every K.
    std::optional<CombinedRun> combined;
    if (o.engine == "combined") {
      Z3Options z3;
      z3.time_limit = o.time_limit;
      if (o.seed_states) z3.seed_states = *o.seed_states;
      combined = run_combined(*model, def, z3, liveness.any());
    }
    const checker::ProtocolSystem system(z3_run && z3_run->trace_model ? *z3_run->trace_model : *model);
    // --reduction symmetry: the mirror automorphism where the instance has one, else a full search and the reason.
    std::string symmetry_off;
    const auto symmetry = o.reduction == "symmetry" ? checker::mirror_symmetry(*model, symmetry_off) : nullptr;
    def.symmetry = symmetry.get();
    checker::CheckResult result = z3_run     ? z3_run->result
                                        : combined ? combined->combined.result
                                                   : checker::breadth_first_search(system, def);
    def.symmetry = nullptr;
    // Liveness: one more exploration, into a stored graph (checker/liveness.hpp).
    std::optional<checker::LivenessResult> live = z3_run || combined ? std::nullopt : run_liveness(system, def, liveness);
    watchdog.name_stop(result.incomplete_reason);
    if (live) watchdog.name_stop(live->incomplete_reason);
    if (!o.quiet && tty && result.stats.seconds >= def.progress_interval_seconds) fmt::print(stderr, "\n");
    const reports::CheckContext ctx{shape.name, result.stats.threads, z3_run ? z3_stats_line(*z3_run) : std::string(),
                                    z3_run && z3_run->all_k ? "any" : ""};
    if (o.json) {
      json_docs.push_back(reports::check_to_json(system, result, ctx));
      if (live) json_docs.back() = reports::with_liveness_json(json_docs.back(), *live);
      if (z3_run) json_docs.back() = with_z3_json(json_docs.back(), *z3_run);
      if (combined) json_docs.back() = with_combined_json(json_docs.back(), *combined);
      if (o.reduction == "symmetry") {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(json_docs.back());
        j["symmetry"] = {{"reduction", symmetry ? "mirror" : "none"},
                         {"off_reason", symmetry ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(symmetry_off)}};
        json_docs.back() = j.dump(2) + "\n";
      }
    } else {
      std::cout << reports::check_to_text(system, result, ctx);
      if (z3_run) std::cout << z3_run->note;
      if (combined) std::cout << combined->note << z3_stats_line(combined->proof);
      if (o.reduction == "symmetry") {
        if (symmetry) {
          fmt::print("  symmetry reduction: mirror: states are counted up to the mirror image (one per orbit); "
                     "counterexamples are replayed as runs of the full model\n");
        } else {
          fmt::print("  symmetry reduction: off: {}\n", symmetry_off);
        }
      }
      if (!o.order_file.empty()) {
        std::string names;
        for (organisms::NodeId id : model->instance().order) names += " " + shape.tree.display_name(id);
        fmt::print("  assembly order from {}:{}\n", o.order_file, names);
      }
      if (live) std::cout << reports::liveness_to_text(*live);
    }
    replays.push_back(std::make_unique<ReplayTally>());
    for (const auto& outcome : result.outcomes) {
      if (!outcome.trace) continue;
      const auto property = static_cast<properties::PropertyId>(outcome.property);
      reports::Trace trace = reports::build_trace(system, *outcome.trace, property, shape.name);
      reports::record_shape_file(trace, shape);
      if (!o.json) fmt::print("  {}: {}\n", properties::info(property).name, trace.violation);
      if (o.replay) {
        const std::string line = replays.back()->replay(trace, shape.name);
        if (!o.json) std::cout << line;
      }
      if (o.print_trace && !o.json) std::cout << reports::trace_to_text(trace);
      if (!o.trace_file.empty() && !trace_json) {
        trace_json = reports::trace_to_json(trace);
        trace_property = properties::info(property).name;
      }
    }
    for (const auto& outcome : live ? live->outcomes : std::vector<checker::LivenessOutcome>{}) {
      if (!outcome.trace) continue;
      reports::Trace trace = reports::build_liveness_trace(system, outcome, shape.name);
      reports::record_shape_file(trace, shape);
      if (!o.json) fmt::print("  {}: {}\n", outcome.property, trace.violation);
      if (o.replay) {
        const std::string line = replays.back()->replay(trace, shape.name);
        if (!o.json) std::cout << line;
      }
      if (o.print_trace && !o.json) std::cout << reports::trace_to_text(trace);
      if (!o.trace_file.empty() && !trace_json) {
        trace_json = reports::trace_to_json(trace);
        trace_property = outcome.property;
      }
    }
    if (o.replay && !o.json) std::cout << replays.back()->summary();
    const int c = reports::exit_code_for(result);
    if (c == 1 || (c == 3 && code == 0)) code = c;
    const int lc = live ? reports::exit_code_for(*live) : 0;
    if (lc == 1 || (lc == 3 && code == 0)) code = lc;
  }
  if (o.replay && o.json) {
    // The reproduction rate, as one more key of each strategy's document.
    for (std::size_t i = 0; i < json_docs.size() && i < replays.size(); ++i) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(json_docs[i]);
      j["replay"] = nlohmann::ordered_json::parse(replays[i]->json());
      json_docs[i] = j.dump(2) + "\n";
    }
  }
  if (o.json) print_json_documents(json_docs);
  return write_trace_file(trace_json, o.trace_file, trace_property, o.json, code);
}

}  // namespace

void register_check_command(CLI::App& app) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Explore every interleaving and decide the safety properties");
  cmd->footer(
      "Exit status: 0 every checked property holds, 1 a property is violated, 3 a limit stopped the search\n"
      "(incomplete: never reported as holds), 2 bad input.");
  cmd->add_option("shape", opts->shape, "A library name, a .shape file or a symbol sequence")->required();
  cmd->add_option("--strategy", opts->strategy, "single, multiple or both")->capture_default_str();
  cmd->add_option("--variant", opts->variant, "Protocol variant: paper or hardened")->capture_default_str();
  cmd->add_option("--free-robots,-k", opts->free_robots,
                  "K, free robots roaming at once (1-8), or 'any': every K (safety properties; see --cap)")->capture_default_str();
  cmd->add_option("--cap", opts->cap,
                  "With --free-robots any: each local state's count is capped at C, C meaning 'C or more' (2-8; default 2)")
      ->check(CLI::Range(model::kMinFreeCap, model::kMaxFreeCap));
  cmd->add_option("--max-k", opts->max_k,
                  "With --free-robots any: a violation of the capped model is checked again at K = C..N (default C + 1)")
      ->check(CLI::Range(1, model::kMaxFreeRobots));
  cmd->add_option("--faults", opts->faults,
                  "Comma-separated: none, ir-loss, ir-loss:KIND, bus-loss, stall, dock-fail, crosstalk, death")->capture_default_str()
      ->check(comma_list());
  cmd->add_option("--property", opts->properties,
                  "Comma-separated: all, no-double-docking, no-overlap, lock-on-sender, shape-correct, beacon-discipline, "
                  "no-deadlock; liveness: always-assemblable, eventually-assembled")
      ->capture_default_str()->check(comma_list());
  cmd->add_option("--threads,-j", opts->threads, "Worker threads; 0 = one per core")
      ->check(CLI::Range(0, 64))->capture_default_str();
  cmd->add_flag("--json", opts->json, "Print one JSON object (an array with --strategy both)");
  cmd->add_option("--trace", opts->trace_file, "Write the first counterexample as JSON to this file ('-': stdout)")
      ->check(non_empty());
  cmd->add_option("--fairness", opts->fairness, kFairnessHelp)->capture_default_str();
  cmd->add_option("--order", opts->order_file,
                  "Single entry: recruit in the assembly order of this file (shape --synthesize-order --order-file)")
      ->check(non_empty());
  cmd->add_flag("--print-trace", opts->print_trace, "Print each counterexample as text");
  cmd->add_option("--max-states", opts->max_states, "Stop (incomplete) beyond this many states; 0 = no limit")
      ->check(unsigned_integer(0, UINT64_MAX));
  cmd->add_option("--max-memory", opts->max_memory, "Stop (incomplete) beyond this much memory, e.g. 512M, 4G")
      ->check(size_value("--max-memory"));
  cmd->add_option("--store", opts->store,
                  "Visited set: compact (quotiented; states of more than 70 bits tree-compressed), plain (whole states), "
                  "auto (states of up to 70 bits plain until the tables reach 1 GiB or a quarter of --max-memory, "
                  "then compact shard by shard; longer states plain)")
      ->check(CLI::IsMember({"auto", "compact", "plain"}))->capture_default_str();
  cmd->add_option("--time-limit", opts->time_limit, "Stop (incomplete) after this many seconds; 0 = no limit")
      ->check(seconds(1.0e7));
  cmd->add_flag("--quiet,-q", opts->quiet, "No progress lines on stderr");
  cmd->add_option("--world", opts->world,
                  "exclusive: free robots have bodies on the grid that occlude, block and get pushed; "
                  "permissive: no bodies, nothing occludes")->capture_default_str();
  cmd->add_flag("--stalled-leave-cell", opts->stalled_leave_cell,
                "Exclusive world: a stalled robot backs out of its cell at once, instead of keeping it until it recovers");
  cmd->add_option("--docking-give-up", opts->docking_give_up, kDockingGiveUpHelp)->capture_default_str();
  cmd->add_flag("--replay", opts->replay,
                "Replay each counterexample with the real controller in Box2D and report the reproduction rate");
  cmd->add_flag("--no-socket", opts->no_socket, "No power socket north of the seed");
  cmd->add_flag("--no-jostling", opts->no_jostling,
                "Robots competing at one face never stall each other (only the stall fault stalls)");
  cmd->add_option("--mutant", opts->mutant,
                  fmt::format("Plant a known bug (for testing the checker; docs/protocol-variants.md): {}",
                              fmt::join(model::mutation_names(), ", ")))->capture_default_str();
  cmd->add_option("--engine", opts->engine,
                  "explicit (breadth-first search at K); z3: prove for every K >= 1 (Spacer), or with --depth "
                  "bounded model checking at K; combined: the search at K beside z3's proof for every K, each "
                  "dropping what the other decided (safety properties)")
      ->check(CLI::IsMember({"explicit", "z3", "combined"}))->capture_default_str();
  cmd->add_option("--reduction", opts->reduction,
                  "none, or por: partial-order reduction of independent sites (safety properties only; counterexamples "
                  "may be longer than the shortest); symmetry: search up to the mirror image of a self-mirror shape "
                  "(multiple entries; safety properties only)")
      ->check(CLI::IsMember({"none", "por", "symmetry"}))->capture_default_str();
  cmd->add_option("--depth", opts->depth, "--engine z3: bounded model checking to this many steps")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed-states", opts->seed_states,
                  fmt::format("--engine z3 without --depth, or combined: explicit states (at K = 1, 2, 3) whose facts filter the "
                              "invariant's candidates and lemmas before Z3 is asked; more take longer and memory but "
                              "leave Z3 fewer wrong lemmas to drop; 0: none [{}]",
                              checker::SymbolicDef{}.seed_states));
  cmd->add_option("--explicit-k", opts->explicit_k,
                  fmt::format("--engine z3 without --depth: what Spacer and BMC leave undecided is searched last by the "
                              "explicit engine at K = 1..N, within the time limit (a violation found is reported at "
                              "the first K that has one); 0: not [{}]",
                              checker::SymbolicDef{}.explicit_k))
      ->check(CLI::Range(0, model::kMaxFreeRobots));
  // ",,," is no list of faults or properties: refused, not read as "none".
  cmd->get_option("--faults")->check(comma_list());
  cmd->get_option("--property")->check(comma_list());
  cmd->callback([opts] { set_exit_code(run_check(*opts)); });
}

namespace {
const CommandRegistration registration{30, register_check_command};
}

}  // namespace morphcheck::cli
