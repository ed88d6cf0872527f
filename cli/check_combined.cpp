#include "check_combined.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <vector>

#include "commands.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::cli {

namespace {

std::string name_of(int property) { return std::string(properties::info(static_cast<properties::PropertyId>(property)).name); }

// "z3", "explicit", "both" or null: what a verdict rests on.
nlohmann::json decided_by(const checker::CombinedOutcome& o) {
  using checker::Verdict;
  if (o.verdict == Verdict::Violated) return "explicit";
  if (o.verdict != Verdict::Holds) return nullptr;
  if (o.proved_for_every_k && o.searched_to_the_end) return "both";
  return o.proved_for_every_k ? "z3" : "explicit";
}

}  // namespace

CombinedRun run_combined(const model::AbstractModel& model, const checker::CheckDef& search, const Z3Options& z3,
                         bool liveness_requested) {
  if (liveness_requested) {
    throw InputError("--engine combined decides the safety properties only; always-assemblable and "
                     "eventually-assembled need the explicit engine");
  }
  checker::CombinedDef def;
  def.search = search;
  def.proof.time_limit_seconds = z3.time_limit;
  def.proof.seed_states = z3.seed_states;
  def.proof.explicit_search.max_memory_bytes = search.max_memory_bytes;  // the proof's seeds and Z3 keep the limit too
  CombinedRun run;
  try {
    run.combined = checker::combined_check(model, def);
  } catch (const checker::SymbolicUnsupported& e) {
    throw InputError(fmt::format("--engine combined: {}", e.what()));
  }
  const checker::SymbolicResult& proof = run.combined.proof;
  run.proof = Z3Run{proof.result, nullptr, 0, true, 0, {}, proof.z3};

  std::vector<std::string> by_z3, by_search, disagree;
  for (const checker::CombinedOutcome& o : run.combined.outcomes) {
    if (o.disagreement) disagree.push_back(name_of(o.property));
    if (o.verdict != checker::Verdict::Holds) continue;
    (o.searched_to_the_end ? by_search : by_z3).push_back(name_of(o.property));
  }
  const checker::CheckResult& r = run.combined.result;
  std::string& note = run.note;
  note = fmt::format("  engine combined: the explicit search at K = {} beside Z3's proof for every K >= 1; "
                     "counterexamples are the search's",
                     model.instance().free_robots);
  if (!by_search.empty()) note += fmt::format("; holds by the search to the end: {}", fmt::join(by_search, ", "));
  if (!by_z3.empty()) {
    note += fmt::format("; holds by Z3's proof for every K (the search {}): {}",
                        r.exhausted ? "also finished" : "did not explore every state", fmt::join(by_z3, ", "));
  }
  if (run.combined.proof_stopped_by_search) note += "; Z3 was stopped once the search had explored every state";
  note += "\n";
  for (const std::string& p : disagree) {
    // Not a verdict question (the counterexample is a run of this model) but
    // a defect in one of the two encodings: said where a gate's log shows it.
    const std::string line = fmt::format("  DISAGREEMENT: {}: Z3 proved it for every K, the explicit search found a "
                                         "counterexample at K = {}; the verdict is the counterexample's. Please report "
                                         "this as a bug.\n",
                                         p, model.instance().free_robots);
    note += line;
    std::cerr << "morphcheck: warning:" << line.substr(1);
  }
  return run;
}

std::string with_combined_json(const std::string& doc, const CombinedRun& run) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(doc);
  const auto& outcomes = run.combined.outcomes;
  nlohmann::ordered_json proved = nlohmann::ordered_json::array();
  nlohmann::ordered_json disagreements = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < outcomes.size() && i < j["verdicts"].size(); ++i) {
    j["verdicts"][i]["decided_by"] = decided_by(outcomes[i]);
    if (outcomes[i].proved_for_every_k) proved.push_back(name_of(outcomes[i].property));
    if (outcomes[i].disagreement) disagreements.push_back(name_of(outcomes[i].property));
  }
  j["engine"] = {{"name", "combined"},
                 {"proof_stopped_by_search", run.combined.proof_stopped_by_search},
                 {"proved_for_every_k", proved},
                 {"disagreements", disagreements}};
  j["z3"] = nlohmann::ordered_json::parse(z3_stats_json(run.proof.z3, true, run.proof.result.stats.seconds).dump());
  return j.dump(2) + "\n";
}

}  // namespace morphcheck::cli
