#include "morphcheck/reports/any_k_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::reports {

using checker::AnyKVerdict;
using nlohmann::json;

namespace {

std::string property_name(int bit) {
  return std::string(properties::info(static_cast<properties::PropertyId>(bit)).name);
}

/// "1..3", "1, 3" or "none": the K a property was checked at.
std::string k_list(const std::vector<int>& ks) {
  if (ks.empty()) return "none";
  bool consecutive = true;
  for (std::size_t i = 1; i < ks.size(); ++i) consecutive = consecutive && ks[i] == ks[i - 1] + 1;
  if (consecutive && ks.size() > 1) return fmt::format("{}..{}", ks.front(), ks.back());
  return fmt::format("{}", fmt::join(ks, ", "));
}

const checker::PropertyOutcome* outcome_of(const checker::CheckResult& r, int property) {
  for (const auto& o : r.outcomes) {
    if (o.property == property) return &o;
  }
  return nullptr;
}

json stats_json(const checker::CheckResult& r) {
  const auto& s = r.stats;
  return {{"states", s.states},
          {"transitions", s.transitions},
          {"depth", s.depth},
          {"seconds", s.seconds},
          {"state_words", s.state_words},
          {"exhausted", r.exhausted},
          {"incomplete_reason", r.incomplete_reason.empty() ? json(nullptr) : json(r.incomplete_reason)}};
}

}  // namespace

int exit_code_for(const checker::AnyKResult& result) {
  bool open = false;
  for (const auto& o : result.outcomes) {
    if (o.verdict == AnyKVerdict::Violated) return 1;
    open = open || o.verdict != AnyKVerdict::Holds;
  }
  return open ? 3 : 0;
}

std::string any_k_to_text(const checker::AnyKResult& r, const CheckContext& ctx) {
  const model::Instance& inst = r.capped_model->instance();
  std::string out = fmt::format("{} ({} robots), {} entry, variant {}, world {}, K = any (cap {}), faults {}{}\n", ctx.shape,
                                inst.target.size(), model::to_string(inst.protocol.strategy),
                                model::to_string(inst.protocol.variant), model::to_string(inst.world), r.cap,
                                model::to_string(inst.faults),
                                inst.protocol.mutation == model::Mutation::None
                                    ? "" : fmt::format(", mutant {}", model::to_string(inst.protocol.mutation)));
  for (const auto& o : r.outcomes) {
    std::string detail;
    switch (o.verdict) {
      case AnyKVerdict::Holds: detail = "  (every K)"; break;
      case AnyKVerdict::Violated: {
        const auto* po = outcome_of(o.witness->result, o.property);
        detail = po && po->trace ? fmt::format("  (at K = {}, counterexample of {} steps)", o.k, po->trace->length())
                                 : fmt::format("  (at K = {})", o.k);
        break;
      }
      case AnyKVerdict::Inconclusive:
        detail = fmt::format("  (the capped model violates it; not reproduced at K = {}{})", k_list(o.k_tried),
                             o.k_incomplete.empty() ? "" : fmt::format(", incomplete at K = {}", k_list(o.k_incomplete)));
        break;
      case AnyKVerdict::Incomplete:
        detail = fmt::format("  ({}{})",
                             o.capped == checker::Verdict::Holds ? "the capped model holds"
                                                                 : "the capped model's search stopped: " +
                                                                       (r.capped.incomplete_reason.empty() ? std::string("search stopped") : r.capped.incomplete_reason),
                             o.k_incomplete.empty() ? "" : fmt::format("; incomplete at K = {}", k_list(o.k_incomplete)));
        break;
    }
    out += fmt::format("  {:<20} {}{}\n", property_name(o.property), checker::to_string(o.verdict), detail);
  }
  const auto& s = r.capped.stats;
  out += fmt::format("  capped model (cap {}, K >= {}): {} states, {} transitions, depth {}, {:.2f} s{}\n", r.cap, r.cap,
                     s.states, s.transitions, s.depth, s.seconds,
                     r.capped.exhausted ? "" : fmt::format(", incomplete: {}", r.capped.incomplete_reason));
  for (const auto& run : r.concrete) {
    const auto& cs = run->result.stats;
    out += fmt::format("  K = {}: {} states, {} transitions, depth {}, {:.2f} s{}\n", run->k, cs.states, cs.transitions,
                       cs.depth, cs.seconds, run->result.exhausted ? "" : fmt::format(", incomplete: {}", run->result.incomplete_reason));
  }
  return out;
}

std::string any_k_to_json(const checker::AnyKResult& r, const CheckContext& ctx) {
  const model::Instance& inst = r.capped_model->instance();
  json props = json::array();
  json verdicts = json::array();
  for (const auto& o : r.outcomes) {
    props.push_back(property_name(o.property));
    json v{{"property", property_name(o.property)},
           {"verdict", checker::to_string(o.verdict)},
           {"capped_verdict", checker::to_string(o.capped)},
           {"k_tried", o.k_tried},
           {"k_incomplete", o.k_incomplete}};
    v["k"] = o.verdict == AnyKVerdict::Violated ? json(o.k) : json(nullptr);
    const auto* po = o.witness ? outcome_of(o.witness->result, o.property) : nullptr;
    v["trace_length"] = po && po->trace ? json(po->trace->length()) : json(nullptr);
    verdicts.push_back(std::move(v));
  }
  json concrete = json::array();
  for (const auto& run : r.concrete) {
    json c = stats_json(run->result);
    c["k"] = run->k;
    concrete.push_back(std::move(c));
  }
  json doc{{"format", kAnyKFormat},
           {"version", kAnyKVersion},
           {"configuration",
            {{"shape", ctx.shape},
             {"sequence", inst.target.sequence()},
             {"robots", inst.target.size()},
             {"strategy", model::to_string(inst.protocol.strategy)},
             {"variant", model::to_string(inst.protocol.variant)},
             {"mutation", model::to_string(inst.protocol.mutation)},
             {"free_robots", "any"},
             {"cap", r.cap},
             {"max_k", r.max_k},
             {"faults", model::to_string(inst.faults)},
             {"socket", inst.grid.socket},
             {"jostling", inst.jostling},
             {"world", model::to_string(inst.world)},
             {"docking_give_up", model::to_string(inst.docking_give_up)},
             {"properties", props},
             {"threads", ctx.threads}}},
           {"verdicts", verdicts},
           {"capped", stats_json(r.capped)},
           {"concrete", concrete}};
  return doc.dump(2) + "\n";
}

}  // namespace morphcheck::reports
