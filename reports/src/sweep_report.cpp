#include "morphcheck/reports/sweep_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace morphcheck::reports {

using checker::CaseStatus;
using checker::SweepCase;
using checker::SweepConfig;
using nlohmann::json;

namespace {

json config_json(const SweepConfig& c) {
  return {{"strategy", c.strategy}, {"variant", c.variant}, {"world", c.world}, {"free_robots", c.free_robots},
          {"faults", c.faults}};
}

SweepConfig config_from(const json& j) {
  SweepConfig c;
  c.strategy = j.at("strategy").get<std::string>();
  c.variant = j.at("variant").get<std::string>();
  c.world = j.at("world").get<std::string>();
  c.free_robots = j.at("free_robots").get<int>();
  c.faults = j.at("faults").get<std::string>();
  return c;
}

checker::Verdict verdict_from(const std::string& word) {
  if (word == "holds") return checker::Verdict::Holds;
  if (word == "violated") return checker::Verdict::Violated;
  if (word == "incomplete") return checker::Verdict::Incomplete;
  throw SweepFormatError(fmt::format("unknown verdict '{}'", word));
}

json text_or_null(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

std::size_t count_cases(const SweepReport& r, bool (*counted)(const SweepCase&)) {
  return static_cast<std::size_t>(std::count_if(r.cases.begin(), r.cases.end(), counted));
}

/// The notes under the summary of the text and markdown reports: how some
/// cases were decided or counted otherwise than by a whole search.
std::vector<std::string> case_notes(const SweepReport& r) {
  std::vector<std::string> notes;
  if (const std::size_t n = count_cases(r, [](const SweepCase& c) { return !c.mirror_of.empty(); })) {
    notes.push_back(fmt::format("{} case{} not searched: each has the outcome of its mirror image under the same "
                                "configuration (multiple entries treats left and right alike; --no-mirror searches them)",
                                n, n == 1 ? "" : "s"));
  }
  if (const std::size_t n = count_cases(r, [](const SweepCase& c) { return c.stopped_when_decided; })) {
    notes.push_back(fmt::format("{} case{} stopped once every property was violated: states counted up to that "
                                "breadth-first level (--explore-all explores everything)",
                                n, n == 1 ? "" : "s"));
  }
  if (const std::size_t n = count_cases(r, [](const SweepCase& c) { return c.states_up_to_mirror; })) {
    notes.push_back(fmt::format("{} case{} of self-mirror shapes searched up to the mirror image: states counted one "
                                "per mirror orbit (--no-symmetry counts every state)",
                                n, n == 1 ? "" : "s"));
  }
  return notes;
}

std::string text_of(const json& j, const char* key) {
  return j.contains(key) && !j.at(key).is_null() ? j.at(key).get<std::string>() : std::string{};
}

}  // namespace

std::vector<SummaryRow> summarize(const SweepReport& r) {
  std::map<std::size_t, SummaryRow> rows;
  for (const SweepCase& c : r.cases) {
    SummaryRow& row = rows[c.robots];
    row.robots = c.robots;
    ++row.cases;
    row.states += c.states;
    row.seconds += c.seconds;
    switch (c.status) {
      case CaseStatus::Holds: ++row.checked; ++row.holds; break;
      case CaseStatus::Violated: ++row.checked; ++row.violated; break;
      case CaseStatus::Incomplete: ++row.checked; ++row.incomplete; break;
      case CaseStatus::Condemned: ++row.condemned; break;
      case CaseStatus::Error: ++row.checked; ++row.errors; break;
    }
  }
  std::vector<SummaryRow> out;
  for (auto& [n, row] : rows) out.push_back(row);
  return out;
}

int exit_code_for(const SweepReport& r) {
  bool incomplete = false;
  for (const SweepCase& c : r.cases) {
    if (c.status == CaseStatus::Violated || c.status == CaseStatus::Error) return 1;
    incomplete = incomplete || c.status == CaseStatus::Incomplete;
  }
  return incomplete ? 3 : 0;
}

std::string sweep_to_json(const SweepReport& r) {
  json configs = json::array();
  for (const auto& c : r.matrix.configs) configs.push_back(config_json(c));
  json cases = json::array();
  for (const SweepCase& c : r.cases) {
    json verdicts = json::array();
    for (const auto& v : c.verdicts) verdicts.push_back({{"property", v.property}, {"verdict", checker::to_string(v.verdict)}});
    cases.push_back({{"shape_index", c.shape_index},
                     {"sequence", c.sequence},
                     {"robots", c.robots},
                     {"configuration", config_json(c.config)},
                     {"status", checker::to_string(c.status)},
                     {"verdicts", verdicts},
                     {"property", text_or_null(c.property)},
                     {"reason", text_or_null(c.reason)},
                     {"trace_file", text_or_null(c.trace_file)},
                     {"states", c.states},
                     {"seconds", c.seconds},
                     {"mirror_of", text_or_null(c.mirror_of)},
                     {"stopped_when_decided", c.stopped_when_decided},
                     {"states_up_to_mirror", c.states_up_to_mirror}});
  }
  json summary = json::array();
  for (const SummaryRow& s : summarize(r)) {
    summary.push_back({{"robots", s.robots}, {"cases", s.cases}, {"checked", s.checked}, {"holds", s.holds},
                       {"violated", s.violated}, {"incomplete", s.incomplete}, {"condemned", s.condemned},
                       {"errors", s.errors}, {"states", s.states}, {"seconds", s.seconds}});
  }
  json doc{{"format", kSweepFormat},
           {"version", kSweepVersion},
           {"matrix",
            {{"shapes", r.matrix.shapes},
             {"shape_count", r.matrix.shape_count},
             {"configurations", configs},
             {"properties", r.matrix.properties},
             {"fairness", r.matrix.fairness}}},
           // 1-based, as --shard I/N takes it.
           {"shard", {{"index", r.shard_index + 1}, {"count", r.shard_count}}},
           {"jobs", r.jobs},
           {"wall_seconds", r.wall_seconds},
           {"summary", summary},
           {"cases", cases}};
  return doc.dump(1) + "\n";
}

SweepReport sweep_from_json(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SweepFormatError(fmt::format("{}: not JSON: {}", where, e.what()));
  }
  try {
    if (!doc.is_object() || doc.value("format", "") != kSweepFormat) {
      throw SweepFormatError(fmt::format("{}: not a {} document", where, kSweepFormat));
    }
    const int version = doc.at("version").get<int>();
    if (version < 1 || version > kSweepVersion) {
      throw SweepFormatError(fmt::format("{}: {} version {} (this morphcheck reads 1 to {})", where, kSweepFormat,
                                         version, kSweepVersion));
    }
    SweepReport r;
    const json& m = doc.at("matrix");
    r.matrix.shapes = m.at("shapes").get<std::string>();
    r.matrix.shape_count = m.at("shape_count").get<std::size_t>();
    for (const json& c : m.at("configurations")) r.matrix.configs.push_back(config_from(c));
    r.matrix.properties = m.at("properties").get<std::string>();
    r.matrix.fairness = m.at("fairness").get<std::string>();
    r.shard_index = doc.at("shard").at("index").get<std::size_t>() - 1;
    r.shard_count = doc.at("shard").at("count").get<std::size_t>();
    r.jobs = doc.value("jobs", 1);
    r.wall_seconds = doc.value("wall_seconds", 0.0);
    for (const json& j : doc.at("cases")) {
      SweepCase c;
      c.shape_index = j.at("shape_index").get<std::size_t>();
      c.sequence = j.at("sequence").get<std::string>();
      c.robots = j.at("robots").get<std::size_t>();
      c.config = config_from(j.at("configuration"));
      const auto status = checker::parse_case_status(j.at("status").get<std::string>());
      if (!status) throw SweepFormatError(fmt::format("{}: unknown case status", where));
      c.status = *status;
      for (const json& v : j.at("verdicts")) {
        c.verdicts.push_back({v.at("property").get<std::string>(), verdict_from(v.at("verdict").get<std::string>())});
      }
      c.property = text_of(j, "property");
      c.reason = text_of(j, "reason");
      c.trace_file = text_of(j, "trace_file");
      c.states = j.at("states").get<std::uint64_t>();
      c.seconds = j.at("seconds").get<double>();
      if (version >= 2) c.mirror_of = text_of(j, "mirror_of");
      // New in version 2 and optional: older reports explored every case.
      c.stopped_when_decided = j.value("stopped_when_decided", false);
      // Optional too: older reports counted every state.
      c.states_up_to_mirror = j.value("states_up_to_mirror", false);
      r.cases.push_back(std::move(c));
    }
    return r;
  } catch (const json::exception& e) {
    throw SweepFormatError(fmt::format("{}: {}", where, e.what()));
  }
}

SweepReport merge_sweeps(const std::vector<SweepReport>& shards) {
  if (shards.empty()) throw SweepFormatError("merge: no reports");
  SweepReport out;
  out.matrix = shards.front().matrix;
  const std::size_t count = shards.front().shard_count;
  std::vector<bool> seen(count, false);
  for (const SweepReport& s : shards) {
    if (!(s.matrix == out.matrix)) throw SweepFormatError("merge: the reports sweep different matrices");
    if (s.shard_count != count) throw SweepFormatError("merge: the reports come from different shard counts");
    if (s.shard_index >= count || seen[s.shard_index]) {
      throw SweepFormatError(fmt::format("merge: shard {}/{} given twice or out of range", s.shard_index + 1, count));
    }
    seen[s.shard_index] = true;
    out.cases.insert(out.cases.end(), s.cases.begin(), s.cases.end());
    out.wall_seconds = std::max(out.wall_seconds, s.wall_seconds);
    out.jobs = std::max(out.jobs, s.jobs);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!seen[i]) throw SweepFormatError(fmt::format("merge: shard {}/{} is missing", i + 1, count));
  }
  // Each shard lists a shape's configurations in matrix order, so a stable
  // sort by shape restores the unsharded order.
  std::stable_sort(out.cases.begin(), out.cases.end(),
                   [](const SweepCase& a, const SweepCase& b) { return a.shape_index < b.shape_index; });
  return out;
}

std::string sweep_to_text(const SweepReport& r) {
  std::string out = fmt::format("sweep: {} shapes ({}), {} configuration{}, properties {}{}\n", r.matrix.shape_count,
                                r.matrix.shapes, r.matrix.configs.size(), r.matrix.configs.size() == 1 ? "" : "s",
                                r.matrix.properties, r.shard_count > 1
                                    ? fmt::format(", shard {}/{}", r.shard_index + 1, r.shard_count) : "");
  out += fmt::format("{:>6} {:>7} {:>8} {:>7} {:>9} {:>11} {:>10} {:>7} {:>12} {:>9}\n", "robots", "cases", "checked",
                     "holds", "violated", "incomplete", "condemned", "errors", "states", "seconds");
  for (const SummaryRow& s : summarize(r)) {
    out += fmt::format("{:>6} {:>7} {:>8} {:>7} {:>9} {:>11} {:>10} {:>7} {:>12} {:>9.2f}\n", s.robots, s.cases,
                       s.checked, s.holds, s.violated, s.incomplete, s.condemned, s.errors, s.states, s.seconds);
  }
  std::string condemned;
  std::string failures;
  for (const SweepCase& c : r.cases) {
    const std::string what = fmt::format("{} ({})", c.sequence.empty() ? "seed" : c.sequence, checker::config_name(c.config));
    if (c.status == CaseStatus::Condemned) condemned += fmt::format("  {}: {}\n", what, c.reason);
    if (c.status == CaseStatus::Violated || c.status == CaseStatus::Incomplete || c.status == CaseStatus::Error) {
      failures += fmt::format("  {} {}: {}{}{}\n", checker::to_string(c.status), what,
                              c.property.empty() ? "" : c.property + ": ", c.reason,
                              c.trace_file.empty() ? "" : " (trace " + c.trace_file + ")");
    }
  }
  if (!condemned.empty()) out += "condemned by the geometry (no search):\n" + condemned;
  if (!failures.empty()) out += "failures:\n" + failures;
  for (const std::string& note : case_notes(r)) out += note + "\n";
  out += fmt::format("{:.2f} s wall, {} job{}\n", r.wall_seconds, r.jobs, r.jobs == 1 ? "" : "s");
  return out;
}

std::string sweep_to_markdown(const SweepReport& r) {
  const int code = exit_code_for(r);
  std::string out = fmt::format("## morphcheck sweep: {}\n\n", code == 0 ? "passed" : code == 1 ? "FAILED" : "INCOMPLETE");
  out += fmt::format("{} shapes ({}), {} configurations, properties `{}`, fairness {}.\n\n", r.matrix.shape_count,
                     r.matrix.shapes, r.matrix.configs.size(), r.matrix.properties, r.matrix.fairness);
  out += "| robots | cases | checked | holds | violated | incomplete | condemned | errors | seconds |\n";
  out += "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SummaryRow& s : summarize(r)) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n", s.robots, s.cases, s.checked, s.holds,
                       s.violated, s.incomplete, s.condemned, s.errors, s.seconds);
  }
  std::string failures;
  std::string condemned;
  for (const SweepCase& c : r.cases) {
    const std::string what = fmt::format("`{}` ({})", c.sequence.empty() ? "seed" : c.sequence, checker::config_name(c.config));
    if (c.status == CaseStatus::Condemned) condemned += fmt::format("- {}: {}\n", what, c.reason);
    if (c.status == CaseStatus::Violated || c.status == CaseStatus::Incomplete || c.status == CaseStatus::Error) {
      failures += fmt::format("- **{}** {}: {}{}{}\n", checker::to_string(c.status), what,
                              c.property.empty() ? "" : "`" + c.property + "` ", c.reason,
                              c.trace_file.empty() ? "" : " (trace `" + c.trace_file + "`)");
    }
  }
  if (!failures.empty()) out += "\n### Failures\n\n" + failures;
  for (const std::string& note : case_notes(r)) out += "\n" + note + "\n";
  if (!condemned.empty()) {
    out += "\n<details><summary>Condemned by the geometry (reported, not searched)</summary>\n\n" + condemned +
           "\n</details>\n";
  }
  return out;
}

}  // namespace morphcheck::reports
