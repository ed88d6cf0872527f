#include "any_k_check.hpp"

#include <fmt/format.h>

#include <charconv>
#include <iostream>
#include <optional>

#include "check_output.hpp"
#include "commands.hpp"
#include "run_watchdog.hpp"
#include "morphcheck/checker/any_k.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/any_k_report.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_shape_file.hpp"

namespace morphcheck::cli {

std::optional<int> parse_free_robots(const std::string& word) {
  if (word == "any") return std::nullopt;
  int k = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), k);
  if (ec != std::errc{} || end != word.data() + word.size() || word.empty()) {
    throw InputError(fmt::format("--free-robots: '{}' is neither 'any' nor a number of free robots from 1 to {}", word,
                                 model::kMaxFreeRobots));
  }
  return k;
}

int run_any_k_check(const organisms::Shape& shape, const std::vector<model::Instance>& instances,
                    const checker::CheckDef& def, const AnyKCheckOptions& o) {
  checker::AnyKDef any;
  if (o.cap != 0) any.cap = o.cap;
  any.max_k = o.max_k;
  int code = 0;
  std::vector<std::string> json_docs;
  std::optional<std::string> trace_json;
  std::string trace_property;
  std::vector<checker::AnyKResult> results;
  for (const model::Instance& inst : instances) {
    try {
      results.push_back(checker::check_any_k(inst, def, any));
    } catch (const model::ModelError& e) {
      throw InputError(e.what());
    }
    checker::AnyKResult& r = results.back();
    // A search the watchdog stopped says which limit it was, not "interrupted".
    if (o.watchdog != nullptr) {
      o.watchdog->name_stop(r.capped.incomplete_reason);
      for (auto& run : r.concrete) o.watchdog->name_stop(run->result.incomplete_reason);
    }
    const reports::CheckContext ctx{shape.name, r.capped.stats.threads, {}, {}};
    if (o.json) {
      json_docs.push_back(reports::any_k_to_json(r, ctx));
    } else {
      std::cout << reports::any_k_to_text(r, ctx);
    }
    for (const auto& outcome : r.outcomes) {
      if (outcome.verdict != checker::AnyKVerdict::Violated || !outcome.witness) continue;
      for (const auto& po : outcome.witness->result.outcomes) {
        if (po.property != outcome.property || !po.trace) continue;
        const auto property = static_cast<properties::PropertyId>(po.property);
        reports::Trace trace = reports::build_trace(*outcome.witness->system, *po.trace, property, shape.name);
        reports::record_shape_file(trace, shape);
        if (!o.json) fmt::print("  {} (K = {}): {}\n", properties::info(property).name, outcome.k, trace.violation);
        if (o.print_trace && !o.json) std::cout << reports::trace_to_text(trace);
        if (!o.trace_file.empty() && !trace_json) {
          trace_json = reports::trace_to_json(trace);
          trace_property = properties::info(property).name;
        }
      }
    }
    const int c = reports::exit_code_for(r);
    if (c == 1 || (c == 3 && code == 0)) code = c;
  }
  if (o.json) print_json_documents(json_docs);
  return write_trace_file(trace_json, o.trace_file, trace_property, o.json, code);
}

}  // namespace morphcheck::cli
