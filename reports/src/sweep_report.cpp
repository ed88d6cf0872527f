#include "morphcheck/reports/sweep_report.hpp"

#include "morphcheck/organisms/text_escape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>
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

/// A whole number from 0 to max, never converted from a negative, a
/// fraction or a larger number (nlohmann's get<> wraps or truncates them).
std::uint64_t whole_at(const json& j, const char* key, std::uint64_t max) {
  const json& v = j.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > max) {
    throw SweepFormatError(fmt::format("'{}': expected a whole number from 0 to {}, got {}", key, max, v.dump()));
  }
  return v.get<std::uint64_t>();
}

/// A finite number of seconds, at least 0.
double seconds_at(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number() || !(v.get<double>() >= 0) || v.get<double>() > 1e12) {
    throw SweepFormatError(fmt::format("'{}': expected a number of seconds, got {}", key, v.dump()));
  }
  return v.get<double>();
}

SweepConfig config_from(const json& j) {
  SweepConfig c;
  c.strategy = j.at("strategy").get<std::string>();
  c.variant = j.at("variant").get<std::string>();
  c.world = j.at("world").get<std::string>();
  c.free_robots = static_cast<int>(whole_at(j, "free_robots", 64));
  c.faults = j.at("faults").get<std::string>();
  return c;
}

checker::Verdict verdict_from(const std::string& word) {
  if (word == "holds") return checker::Verdict::Holds;
  if (word == "violated") return checker::Verdict::Violated;
  if (word == "incomplete") return checker::Verdict::Incomplete;
  throw SweepFormatError(fmt::format("unknown verdict '{}'", word));
}

/// More shapes or shards than any sweep has (the cases are held in memory).
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 32;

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

/// Text from a report (a path, a reason, a name) as plain markdown: no raw
/// HTML, no emphasis or link, no table cell or line broken, no control byte.
std::string md_text(std::string_view text) {
  std::string out;
  for (const char c : organisms::escape_text(text)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\\': case '`': case '*': case '_': case '[': case ']': case '|': case '#': case '!':
        out += '\\';
        out += c;
        break;
      default: out += c;
    }
  }
  return out;
}

/// The same inside a `code span`, where nothing but a backquote is markup.
std::string md_code(std::string_view text) {
  std::string out = organisms::escape_text(text);
  std::replace(out.begin(), out.end(), '`', '\'');
  return "`" + out + "`";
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
           {"build", r.build},
           {"jobs", r.jobs},
           {"wall_seconds", r.wall_seconds},
           {"summary", summary},
           {"cases", cases}};
  return doc.dump(1) + "\n";
}

namespace {

SweepCase case_from(const json& j, int version) {
  SweepCase c;
  c.shape_index = whole_at(j, "shape_index", kMaxCount);
  c.sequence = j.at("sequence").get<std::string>();
  c.robots = whole_at(j, "robots", 64);
  c.config = config_from(j.at("configuration"));
  const auto status = checker::parse_case_status(j.at("status").get<std::string>());
  if (!status) throw SweepFormatError(fmt::format("unknown case status {}", j.at("status").dump()));
  c.status = *status;
  for (const json& v : j.at("verdicts")) {
    c.verdicts.push_back({v.at("property").get<std::string>(), verdict_from(v.at("verdict").get<std::string>())});
  }
  c.property = text_of(j, "property");
  c.reason = text_of(j, "reason");
  c.trace_file = text_of(j, "trace_file");
  c.states = whole_at(j, "states", UINT64_MAX);
  c.seconds = seconds_at(j, "seconds");
  if (version >= 2) c.mirror_of = text_of(j, "mirror_of");
  // New in version 2 and optional: older reports explored every case.
  c.stopped_when_decided = j.contains("stopped_when_decided") && j.at("stopped_when_decided").get<bool>();
  // Optional too: older reports counted every state.
  c.states_up_to_mirror = j.contains("states_up_to_mirror") && j.at("states_up_to_mirror").get<bool>();
  return c;
}

}  // namespace

SweepReport sweep_from_json(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // Not only a parse error: a number no double holds (1e999) is out_of_range
    // (found by fuzz_sweep_shard: it escaped as a library exception, exit 1).
    throw SweepFormatError(organisms::escape_text(fmt::format("{}: not JSON: {}", where, e.what())));
  }
  std::string at;  // the JSON path being read, for the message
  try {
    if (!doc.is_object() || doc.value("format", "") != kSweepFormat) {
      throw SweepFormatError(fmt::format("not a {} document", kSweepFormat));
    }
    const auto version = static_cast<int>(whole_at(doc, "version", 1000));
    if (version < 1 || version > kSweepVersion) {
      throw SweepFormatError(fmt::format("{} version {} (this morphcheck reads 1 to {})", kSweepFormat, version, kSweepVersion));
    }
    SweepReport r;
    const json& m = doc.at("matrix");
    r.matrix.shapes = m.at("shapes").get<std::string>();
    r.matrix.shape_count = whole_at(m, "shape_count", kMaxCount);
    for (const json& c : m.at("configurations")) r.matrix.configs.push_back(config_from(c));
    r.matrix.properties = m.at("properties").get<std::string>();
    r.matrix.fairness = m.at("fairness").get<std::string>();
    r.shard_count = whole_at(doc.at("shard"), "count", kMaxCount);
    const std::uint64_t index = whole_at(doc.at("shard"), "index", r.shard_count);
    if (r.shard_count == 0 || index == 0) throw SweepFormatError("'shard': expected 1 <= index <= count");
    r.shard_index = index - 1;
    r.jobs = doc.contains("jobs") ? static_cast<int>(whole_at(doc, "jobs", 4096)) : 1;
    r.wall_seconds = doc.contains("wall_seconds") ? seconds_at(doc, "wall_seconds") : 0.0;
    if (version >= 3) r.build = doc.at("build").get<std::string>();
    const json& cases = doc.at("cases");
    if (!cases.is_array()) throw SweepFormatError("'cases': expected an array");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      at = fmt::format(" /cases/{}", i);
      r.cases.push_back(case_from(cases[i], version));
    }
    return r;
  } catch (const json::exception& e) {
    throw SweepFormatError(organisms::escape_text(fmt::format("{}:{}: {}", where, at, e.what())));
  } catch (const SweepFormatError& e) {
    throw SweepFormatError(organisms::escape_text(fmt::format("{}:{}: {}", where, at, e.what())));
  }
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
  out += fmt::format("{} shapes ({}), {} configurations, properties {}, fairness {}.\n\n", r.matrix.shape_count,
                     md_text(r.matrix.shapes), r.matrix.configs.size(), md_code(r.matrix.properties), md_text(r.matrix.fairness));
  out += "| robots | cases | checked | holds | violated | incomplete | condemned | errors | seconds |\n";
  out += "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SummaryRow& s : summarize(r)) {
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n", s.robots, s.cases, s.checked, s.holds,
                       s.violated, s.incomplete, s.condemned, s.errors, s.seconds);
  }
  std::string failures;
  std::string condemned;
  for (const SweepCase& c : r.cases) {
    const std::string what =
        fmt::format("{} ({})", md_code(c.sequence.empty() ? "seed" : c.sequence), md_text(checker::config_name(c.config)));
    if (c.status == CaseStatus::Condemned) condemned += fmt::format("- {}: {}\n", what, md_text(c.reason));
    if (c.status == CaseStatus::Violated || c.status == CaseStatus::Incomplete || c.status == CaseStatus::Error) {
      failures += fmt::format("- **{}** {}: {}{}{}\n", checker::to_string(c.status), what,
                              c.property.empty() ? "" : md_code(c.property) + " ", md_text(c.reason),
                              c.trace_file.empty() ? "" : " (trace " + md_code(c.trace_file) + ")");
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
