#include "morphcheck/reports/check_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/properties/by_construction.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::reports {

using checker::Verdict;
using nlohmann::json;

namespace {

std::string property_name(int bit) {
  return std::string(properties::info(static_cast<properties::PropertyId>(bit)).name);
}

/// Why a property that holds could not have failed, when the instance's
/// world rules every violation out (properties/by_construction.hpp); empty
/// when the search decided it.
std::string_view holds_by(const checker::ProtocolSystem& system, const checker::PropertyOutcome& o) {
  if (o.verdict != Verdict::Holds || o.property >= properties::kPropertyCount) return {};
  return properties::holds_by(system.model(), static_cast<properties::PropertyId>(o.property));
}

json configuration(const checker::ProtocolSystem& system, const checker::CheckResult& r, const CheckContext& ctx) {
  const model::Instance& inst = system.model().instance();
  json props = json::array();
  for (const auto& o : r.outcomes) props.push_back(property_name(o.property));
  return {{"shape", ctx.shape},
          {"sequence", inst.target.sequence()},
          {"robots", inst.target.size()},
          {"strategy", model::to_string(inst.protocol.strategy)},
          {"variant", model::to_string(inst.protocol.variant)},
          {"mutation", model::to_string(inst.protocol.mutation)},
          {"free_robots", inst.free_robots},
          {"faults", model::to_string(inst.faults)},
          {"socket", inst.grid.socket},
          {"jostling", inst.jostling},
          {"world", model::to_string(inst.world)},
          {"docking_give_up", model::to_string(inst.docking_give_up)},
          {"properties", props},
          {"threads", ctx.threads}};
}

}  // namespace

int exit_code_for(const checker::CheckResult& result) {
  bool incomplete = false;
  for (const auto& o : result.outcomes) {
    if (o.verdict == Verdict::Violated) return 1;
    incomplete = incomplete || o.verdict == Verdict::Incomplete || o.verdict == Verdict::Bounded;
  }
  return incomplete ? 3 : 0;
}

std::string check_to_text(const checker::ProtocolSystem& system, const checker::CheckResult& r, const CheckContext& ctx) {
  const model::Instance& inst = system.model().instance();
  std::string out = fmt::format("{} ({} robots), {} entry, variant {}, world {}, K = {}, faults {}{}\n", ctx.shape,
                                inst.target.size(), model::to_string(inst.protocol.strategy),
                                model::to_string(inst.protocol.variant), model::to_string(inst.world),
                                ctx.k_label.empty() ? std::to_string(inst.free_robots) : ctx.k_label,
                                model::to_string(inst.faults),
                                inst.protocol.mutation == model::Mutation::None
                                    ? "" : fmt::format(", mutant {}", model::to_string(inst.protocol.mutation)));
  for (const auto& o : r.outcomes) {
    std::string detail;
    if (o.verdict == Verdict::Violated) {
      detail = o.trace ? fmt::format("  (counterexample of {} steps)", o.trace->length())
                       : fmt::format("  (at depth {})", o.depth);
    } else if (o.verdict == Verdict::Incomplete) {
      detail = fmt::format("  ({})", r.incomplete_reason.empty() ? "search stopped" : r.incomplete_reason);
    } else if (o.verdict == Verdict::Bounded) {
      detail = fmt::format(" {}", o.depth);
    } else if (const std::string_view by = holds_by(system, o); !by.empty()) {
      detail = fmt::format(": by {}", properties::holds_by_words(by));
    }
    out += fmt::format("  {:<20} {}{}\n", property_name(o.property), checker::to_string(o.verdict), detail);
  }
  const auto& s = r.stats;
  if (!ctx.stats_line.empty()) return out + ctx.stats_line;
  out += fmt::format("  {} states, {} transitions, depth {}, {:.2f} s, {:.1f} bytes/state, {} thread{}\n", s.states,
                     s.transitions, s.depth, s.seconds, s.bytes_per_state, s.threads, s.threads == 1 ? "" : "s");
  if (s.reduction) {
    const std::string why = system.reduction_unsupported();
    out += why.empty()
               ? fmt::format("  partial-order reduction: {} states expanded with an ample set, {} fully; a counterexample "
                             "is a run of the full model, not always the shortest\n",
                             s.reduced_expansions, s.full_expansions)
               : fmt::format("  partial-order reduction: off for this instance ({}): every state expanded fully\n", why);
  }
  return out;
}

std::string check_to_json(const checker::ProtocolSystem& system, const checker::CheckResult& r, const CheckContext& ctx) {
  json verdicts = json::array();
  for (const auto& o : r.outcomes) {
    json v{{"property", property_name(o.property)}, {"verdict", checker::to_string(o.verdict)}};
    v["trace_length"] = o.trace ? json(o.trace->length()) : json(nullptr);
    v["depth"] = o.verdict == Verdict::Violated || o.verdict == Verdict::Bounded ? json(o.depth) : json(nullptr);
    const std::string_view by = holds_by(system, o);
    v["holds_by"] = by.empty() ? json(nullptr) : json(std::string(by));
    verdicts.push_back(std::move(v));
  }
  const auto& s = r.stats;
  json doc{{"format", kCheckFormat},
           {"version", kCheckVersion},
           {"configuration", configuration(system, r, ctx)},
           {"verdicts", verdicts},
           {"exhausted", r.exhausted},
           {"stats",
            {{"states", s.states},
             {"transitions", s.transitions},
             {"depth", s.depth},
             {"seconds", s.seconds},
             {"bytes_per_state", s.bytes_per_state},
             {"peak_memory_bytes", s.peak_memory_bytes},
             {"state_words", s.state_words}}}};
  // The visited set's layout at the end (docs/checker.md, "Visited set"):
  // only for a search that stored states.
  if (s.store) {
    doc["stats"]["store"] = {{"key_bits", s.store->key_bits == 0 ? json(nullptr) : json(s.store->key_bits)},
                             {"compact_shards", s.store->compact_shards},
                             {"shards", s.store->shards}};
  }
  // Partial-order reduction (docs/checker.md): counterexamples are real
  // runs, not always the shortest.
  doc["reduction"] = s.reduction ? "por" : "none";
  if (s.reduction) {
    doc["stats"]["reduced_expansions"] = s.reduced_expansions;
    doc["stats"]["full_expansions"] = s.full_expansions;
    const std::string why = system.reduction_unsupported();
    doc["reduction_off_reason"] = why.empty() ? json(nullptr) : json(why);
  }
  doc["incomplete_reason"] = r.incomplete_reason.empty() ? json(nullptr) : json(r.incomplete_reason);
  return doc.dump(2) + "\n";
}

}  // namespace morphcheck::reports
