#include "morphcheck/reports/liveness_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::reports {

using checker::Verdict;
using nlohmann::json;

namespace {

std::string optional_text(const auto& v) { return v ? fmt::format("{}", *v) : std::string("-"); }

json optional_json(const auto& v) { return v ? json(*v) : json(nullptr); }

json metrics_json(const checker::CompletionMetrics& m) {
  if (!m.computed) return nullptr;
  return {{"fewest_steps", optional_json(m.fewest_steps)},
          {"fewest_rounds", optional_json(m.fewest_rounds)},
          {"most_rounds", optional_json(m.most_rounds)},
          {"almost_sure", m.almost_sure},
          // JSON has no infinity: null when completion is not almost sure.
          {"expected_steps", std::isfinite(m.expected_steps) ? json(m.expected_steps) : json(nullptr)}};
}

json member(const checker::LivenessResult& r) {
  json verdicts = json::array();
  for (const auto& o : r.outcomes) {
    json v{{"property", o.property}, {"verdict", checker::to_string(o.verdict)}};
    v["trace_length"] = o.trace ? json(o.trace->length()) : json(nullptr);
    v["loop_start"] = o.trace && o.trace->loop_start ? json(*o.trace->loop_start) : json(nullptr);
    v["reason"] = o.reason.empty() ? json(nullptr) : json(o.reason);
    verdicts.push_back(std::move(v));
  }
  json doc{{"fairness", checker::to_string(r.fairness)},
           {"verdicts", verdicts},
           {"exhausted", r.exhausted},
           {"metrics", metrics_json(r.metrics)},
           {"graph",
            {{"states", r.stats.states},
             {"edges", r.stats.edges},
             {"goal_states", r.stats.goal_states},
             {"bytes", r.stats.graph_bytes},
             {"seconds", r.stats.seconds}}}};
  doc["incomplete_reason"] = r.incomplete_reason.empty() ? json(nullptr) : json(r.incomplete_reason);
  return doc;
}

}  // namespace

int exit_code_for(const checker::LivenessResult& result) {
  bool incomplete = false;
  for (const auto& o : result.outcomes) {
    if (o.verdict == Verdict::Violated) return 1;
    incomplete = incomplete || o.verdict == Verdict::Incomplete;
  }
  return incomplete ? 3 : 0;
}

std::string liveness_to_text(const checker::LivenessResult& r) {
  std::string out;
  for (const auto& o : r.outcomes) {
    std::string detail;
    if (o.verdict == Verdict::Violated && o.trace) {
      detail = o.trace->loop_start ? fmt::format("  (lasso: {} steps, the cycle from step {})", o.trace->length(),
                                                 *o.trace->loop_start)
                                   : fmt::format("  (counterexample of {} steps)", o.trace->length());
    } else if (o.verdict == Verdict::Incomplete) {
      detail = fmt::format("  ({})", r.incomplete_reason.empty() ? "search stopped" : r.incomplete_reason);
    }
    const std::string name = o.property == checker::kEventuallyAssembled
                                 ? fmt::format("{} ({})", o.property, checker::to_string(r.fairness))
                                 : o.property;
    out += fmt::format("  {:<20} {}{}\n", name, checker::to_string(o.verdict), detail);
  }
  const auto& m = r.metrics;
  if (m.computed) {
    out += fmt::format("  completion: fewest {} steps, docking rounds {} to {}, {} under a random scheduler\n",
                       optional_text(m.fewest_steps), optional_text(m.fewest_rounds), optional_text(m.most_rounds),
                       std::isfinite(m.expected_steps) ? fmt::format("expected {:.1f} steps", m.expected_steps)
                                                       : std::string("completion not almost sure"));
  }
  out += fmt::format("  liveness graph: {} states, {} edges, {:.1f} MiB, {:.2f} s\n", r.stats.states, r.stats.edges,
                     static_cast<double>(r.stats.graph_bytes) / (1 << 20), r.stats.seconds);
  return out;
}

std::string liveness_json_member(const checker::LivenessResult& r) { return member(r).dump(); }

std::string with_liveness_json(const std::string& check_json, const checker::LivenessResult& r) {
  json doc = json::parse(check_json);
  doc["liveness"] = member(r);
  return doc.dump(2) + "\n";
}

Trace build_liveness_trace(const checker::ProtocolSystem& system, const checker::LivenessOutcome& outcome,
                           const std::string& shape_name) {
  if (!outcome.trace) throw std::logic_error("build_liveness_trace: no counterexample");
  // The steps are built as for any counterexample; the property, the
  // sentence on the violation and the cycle's start are the liveness ones.
  Trace t = build_trace(system, *outcome.trace, properties::PropertyId::NoDeadlock, shape_name);
  t.config.property = outcome.property;
  t.violation = outcome.reason;
  if (outcome.trace->loop_start) t.loop_start = static_cast<int>(*outcome.trace->loop_start);
  return t;
}

}  // namespace morphcheck::reports
