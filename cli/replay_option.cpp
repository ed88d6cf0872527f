#include "replay_option.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "commands.hpp"
#include "replay_scenario.hpp"

namespace morphcheck::cli {

std::string ReplayTally::replay(const reports::Trace& trace, const std::string& what) {
  nlohmann::ordered_json j;
  j["case"] = what;
  j["property"] = trace.config.property;
  std::string line;
  try {
    const sim::ReplayScenario sc = replay_scenario(trace);
    const sim::ReplayOptions options;
    sim::ReplayResult r = sim::replay(sc, options);
    r.verification = "written by this search (not verified again)";
    j["configuration"] = replay_configuration(trace.config, options, r);
    j["outcome"] = sim::to_string(r.outcome);
    j["verdict"] = replay_verdict(r);
    j["settings"] = r.settings;
    j["placement"] = r.placement.index;
    switch (r.outcome) {
      case sim::ReplayOutcome::reproduced:
        line = fmt::format("{} at {:.1f} s: {}", replay_verdict(r), r.failed_at_s.value_or(0.0), r.monitor);
        for (const std::string& s : r.settings) line += "; " + s;
        j["failed_at_s"] = r.failed_at_s.value_or(0.0);
        j["monitor"] = r.monitor;
        break;
      case sim::ReplayOutcome::not_reproduced:
        line = fmt::format("not reproduced, step {}: {} (world rule: {})", r.diverged_step, r.physics, r.world_rule);
        j["diverged_step"] = r.diverged_step;
        j["physics"] = r.physics;
        j["world_rule"] = r.world_rule;
        break;
      case sim::ReplayOutcome::error:
        line = "error: " + r.error;
        j["error"] = r.error;
        break;
    }
    j["trajectory_hash"] = fmt::format("{:016x}", r.trajectory_hash);
    const std::lock_guard lock(mutex_);
    ++replayed_;
    if (r.outcome == sim::ReplayOutcome::reproduced) ++(r.settings.empty() ? reproduced_ : reproduced_named_);
    outcomes_.push_back(j.dump());
  } catch (const InputError& e) {
    line = std::string("error: ") + e.what();
    j["outcome"] = "error";
    j["verdict"] = "error";
    j["error"] = e.what();
    const std::lock_guard lock(mutex_);
    ++replayed_;
    outcomes_.push_back(j.dump());
  }
  return fmt::format("  replay of {}: {}\n", trace.config.property, line);
}

int ReplayTally::replayed() const {
  const std::lock_guard lock(mutex_);
  return replayed_;
}

int ReplayTally::reproduced() const {
  const std::lock_guard lock(mutex_);
  return reproduced_;
}

int ReplayTally::reproduced_with_settings() const {
  const std::lock_guard lock(mutex_);
  return reproduced_named_;
}

std::string ReplayTally::summary() const {
  const std::lock_guard lock(mutex_);
  if (replayed_ == 0) return "replay: no counterexample to replay\n";
  return fmt::format("replay: {} of {} counterexamples reproduced ({:.0f}%), {} more with named settings\n",
                     reproduced_, replayed_, 100.0 * reproduced_ / replayed_, reproduced_named_);
}

std::string ReplayTally::json() const {
  const std::lock_guard lock(mutex_);
  nlohmann::ordered_json j;
  j["replayed"] = replayed_;
  j["reproduced"] = reproduced_;
  j["reproduced_with_named_settings"] = reproduced_named_;
  j["rate"] = replayed_ == 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(double(reproduced_) / replayed_);
  // In a stable order for any -j: the outcomes are finished in any order, and
  // each one's text (case, property, configuration first) sorts them.
  std::vector<std::string> sorted = outcomes_;
  std::sort(sorted.begin(), sorted.end());
  j["outcomes"] = nlohmann::ordered_json::array();
  for (const std::string& o : sorted) j["outcomes"].push_back(nlohmann::ordered_json::parse(o));
  return j.dump();
}

}  // namespace morphcheck::cli
