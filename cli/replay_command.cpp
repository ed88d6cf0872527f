// `morphcheck replay TRACE.json`: could this counterexample happen to real
// robots? Verifies the trace as `morphcheck trace` does (a file that is not a
// run of its model ending in a violation is refused, exit 2), turns it into
// a Box2D scenario, runs it with the real controller (sim/replay.hpp), and
// says `reproduced` (with the
// simulated time at which the property failed), `not reproduced` (with the
// step at which the physics went another way, what it did, and the world
// rule of docs/model-semantics.md, "The world" that points at), or `error`.
//
// Exit codes, in the spirit of `check`'s: 0 reproduced (the counterexample
// is real); 1 not reproduced (the abstraction is at fault, and the report
// says where); 3 error (the replay could not decide: a scene it cannot
// build, or its simulated time limit; nothing claimed); 2 bad input.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "atomic_write.hpp"
#include "bounded_read.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "replay_page.hpp"
#include "replay_scenario.hpp"
#include "text_escape.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_verify.hpp"
#include "morphcheck/sim/animation.hpp"

namespace morphcheck::cli {

namespace {

constexpr int kExitNotReproduced = 1;
constexpr int kExitReplayError = 3;

struct ReplayOptions {
  std::string file;
  std::uint64_t seed = 1;
  std::string animate;
  bool json = false;
  double time_limit_s = 3600.0;
};

int run_replay(const ReplayOptions& o) {
  refuse_overlapping_paths({{"FILE", o.file}}, {{"--animate", o.animate}});
  const std::string text = read_input_file(o.file, "trace file");
  reports::Trace trace;
  std::string verification;
  try {
    trace = reports::trace_from_json(text, o.file);
    // The same check as `morphcheck trace`: only a run of its model is replayed.
    verification = reports::verify_trace(trace, o.file).summary;
  } catch (const reports::TraceFormatError& e) {
    fmt::print(stderr, "{}\n", escape_text(e.what(), true));
    return kExitBadInput;
  }
  sim::ReplayScenario scenario;
  try {
    scenario = replay_scenario(trace);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", o.file, e.what()));
  }
  sim::ReplayOptions options;
  options.seed = o.seed;
  options.time_limit_s = o.time_limit_s;
  std::unique_ptr<sim::AnimationRecorder> recorder;
  if (!o.animate.empty()) {
    recorder = std::make_unique<sim::AnimationRecorder>(2);
    options.animation = recorder.get();
  }
  sim::ReplayResult r = sim::replay(scenario, options);
  r.verification = verification;
  if (recorder) {
    recorder->set_marks(replay_animation_marks(r, scenario));
    recorder->set_summary(replay_page_summary(r, scenario, trace));
    try {
      write_file_atomically(o.animate, recorder->html(fmt::format("morphcheck replay {} seed {}", o.file, o.seed)));
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
  }
  // The text repeats fields of the trace file (events, robot names): escaped for the terminal.
  std::cout << (o.json ? replay_json(r, trace, scenario, options, o.file) : escape_text(replay_text(r, scenario), true));
  switch (r.outcome) {
    case sim::ReplayOutcome::reproduced: return kExitSuccess;
    case sim::ReplayOutcome::not_reproduced: return kExitNotReproduced;
    case sim::ReplayOutcome::error: return kExitReplayError;
  }
  return kExitReplayError;
}

}  // namespace

void register_replay_command(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Replay a counterexample trace with the real controller in Box2D: reproduced or not, and why");
  cmd->add_option("file", options->file,
                  "A trace written by `morphcheck check --trace` (verified as `morphcheck trace` does)")
      ->required();
  cmd->add_option("--seed", options->seed, "The simulation's seed (noise, random walks)")->capture_default_str()
      ->check(unsigned_integer(0, UINT64_MAX));
  cmd->add_option("--animate", options->animate,
                  "Write a self-contained HTML page that plays the replay, the trace's steps marked on its slider")
      ->check(non_empty());
  cmd->add_flag("--json", options->json, "Print one JSON object (format morphcheck-replay)");
  cmd->add_option("--time-limit", options->time_limit_s, "Simulated seconds before the replay gives up (exit 3)")
      ->check(seconds(1e6, 1))
      ->capture_default_str();
  cmd->footer(
      "Exit status: 0 reproduced, 1 not reproduced (the report names the step where the run diverged and the world "
      "rule it points at), 3 error (the replay could not decide; nothing claimed), 2 bad input.");
  cmd->callback([options] { set_exit_code(run_replay(*options)); });
}

namespace {
const CommandRegistration registration{45, register_replay_command};
}

}  // namespace morphcheck::cli
