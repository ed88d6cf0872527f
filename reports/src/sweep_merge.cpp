// `morphcheck merge` joins shards only after proving that they partition
// the sweep's matrix: a shard missing, emptied, copied or edited must not
// merge into a report that looks whole (issue 27, item 2).

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/reports/sweep_report.hpp"

namespace morphcheck::reports {

using checker::CaseStatus;
using checker::SweepCase;
using checker::Verdict;

namespace {

std::string case_name(const SweepCase& c) {
  return fmt::format("case {} ({}, {})", c.shape_index, c.sequence.empty() ? "seed" : c.sequence,
                     checker::config_name(c.config));
}

[[noreturn]] void refuse(const SweepCase& c, const std::string& why) {
  throw SweepFormatError(fmt::format("merge: {}: {}", case_name(c), why));
}

std::string first_with(const SweepCase& c, Verdict v) {
  for (const auto& pv : c.verdicts) {
    if (pv.verdict == v) return pv.property;
  }
  return {};
}

/// The status a case's verdicts give (run_sweep_case's rule), for a case that was searched.
CaseStatus status_of_verdicts(const SweepCase& c) {
  if (!first_with(c, Verdict::Violated).empty()) return CaseStatus::Violated;
  if (!first_with(c, Verdict::Incomplete).empty()) return CaseStatus::Incomplete;
  return CaseStatus::Holds;
}

std::vector<std::string> property_names(const SweepCase& c) {
  std::vector<std::string> names;
  for (const auto& v : c.verdicts) names.push_back(v.property);
  return names;
}

/// A case agrees with itself: its status is what its verdicts say, the
/// property named is the first violated (or incomplete) one, and its counts
/// are those of a search that was made (or of none).
void check_case(const SweepCase& c, const std::vector<std::string>& properties) {
  try {
    if (organisms::parse_sequence(c.sequence).size() != c.robots) {
      refuse(c, fmt::format("{} robots, but its sequence has {}", c.robots, organisms::parse_sequence(c.sequence).size()));
    }
  } catch (const organisms::ParseError& e) {
    refuse(c, fmt::format("not a shape: {}", e.what()));
  }
  const bool searched = c.status != CaseStatus::Condemned && c.status != CaseStatus::Error;
  if (!searched) {
    if (!c.verdicts.empty() || c.states != 0) refuse(c, fmt::format("{} with verdicts or states", checker::to_string(c.status)));
    if (c.reason.empty()) refuse(c, fmt::format("{} without a reason", checker::to_string(c.status)));
    return;
  }
  if (property_names(c) != properties) refuse(c, "its verdicts are not of the sweep's properties");
  const CaseStatus expected = status_of_verdicts(c);
  if (c.status != expected) {
    refuse(c, fmt::format("status {}, but its verdicts make it {}", checker::to_string(c.status), checker::to_string(expected)));
  }
  const std::string named = expected == CaseStatus::Violated   ? first_with(c, Verdict::Violated)
                            : expected == CaseStatus::Incomplete ? first_with(c, Verdict::Incomplete)
                                                                 : std::string{};
  if (c.property != named) refuse(c, fmt::format("names property '{}', but its verdicts name '{}'", c.property, named));
  if (expected == CaseStatus::Holds && c.states == 0) refuse(c, "holds with 0 states explored");
  if (expected != CaseStatus::Violated && !c.trace_file.empty()) refuse(c, "a trace file without a violation");
}

/// Where each case stands in the matrix: (shape index, configuration index).
using Slot = std::pair<std::size_t, std::size_t>;

void check_shard(const SweepReport& s, std::set<Slot>& seen, std::map<std::size_t, std::string>& sequence_of,
                 std::vector<std::string>& properties) {
  const auto& configs = s.matrix.configs;
  for (const SweepCase& c : s.cases) {
    if (c.shape_index >= s.matrix.shape_count) {
      refuse(c, fmt::format("shape {} is not in the matrix ({} shapes)", c.shape_index, s.matrix.shape_count));
    }
    if (c.shape_index % s.shard_count != s.shard_index) {
      refuse(c, fmt::format("given in shard {}/{}, but it belongs to shard {}/{}", s.shard_index + 1, s.shard_count,
                            c.shape_index % s.shard_count + 1, s.shard_count));
    }
    const auto k = static_cast<std::size_t>(std::find(configs.begin(), configs.end(), c.config) - configs.begin());
    if (k == configs.size()) refuse(c, "its configuration is not in the matrix");
    if (!seen.insert({c.shape_index, k}).second) refuse(c, "given twice");
    const auto [it, fresh] = sequence_of.emplace(c.shape_index, c.sequence);
    if (!fresh && it->second != c.sequence) refuse(c, fmt::format("shape {} is also given as {}", c.shape_index, it->second));
    if (properties.empty() && c.status != CaseStatus::Condemned && c.status != CaseStatus::Error) properties = property_names(c);
    check_case(c, properties);
  }
}

}  // namespace

SweepReport merge_sweeps(const std::vector<SweepReport>& shards) {
  if (shards.empty()) throw SweepFormatError("merge: no reports");
  SweepReport out;
  out.matrix = shards.front().matrix;
  out.build = shards.front().build;
  const std::size_t count = shards.front().shard_count;
  std::vector<bool> given(count, false);
  std::set<Slot> seen;
  std::map<std::size_t, std::string> sequence_of;
  std::vector<std::string> properties;
  for (const SweepReport& s : shards) {
    if (!(s.matrix == out.matrix)) throw SweepFormatError("merge: the reports sweep different matrices");
    if (s.build != out.build) {
      throw SweepFormatError(fmt::format("merge: the reports come from different builds ('{}' and '{}')", out.build, s.build));
    }
    if (s.shard_count != count) throw SweepFormatError("merge: the reports come from different shard counts");
    if (s.shard_index >= count || given[s.shard_index]) {
      throw SweepFormatError(fmt::format("merge: shard {}/{} given twice or out of range", s.shard_index + 1, count));
    }
    given[s.shard_index] = true;
    check_shard(s, seen, sequence_of, properties);
    out.cases.insert(out.cases.end(), s.cases.begin(), s.cases.end());
    out.wall_seconds = std::max(out.wall_seconds, s.wall_seconds);
    out.jobs = std::max(out.jobs, s.jobs);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!given[i]) throw SweepFormatError(fmt::format("merge: shard {}/{} is missing", i + 1, count));
  }
  // Every case seen once and every seen case in the matrix: the matrix is
  // whole exactly when as many were seen as it has. Else name the first gap.
  if (seen.size() != out.matrix.shape_count * out.matrix.configs.size()) {
    for (std::size_t i = 0; i < out.matrix.shape_count; ++i) {
      for (std::size_t k = 0; k < out.matrix.configs.size(); ++k) {
        if (seen.count({i, k}) != 0) continue;
        throw SweepFormatError(fmt::format("merge: case {} ({}) of shard {}/{} is missing", i,
                                           checker::config_name(out.matrix.configs[k]), i % count + 1, count));
      }
    }
  }
  std::set<std::string> sequences;
  for (const auto& [index, sequence] : sequence_of) {
    if (!sequences.insert(sequence).second) {
      throw SweepFormatError(fmt::format("merge: shape {} ({}) is given under two indices", index, sequence.empty() ? "seed" : sequence));
    }
  }
  // The unsharded order: by shape, then by the matrix's configuration order.
  const auto& configs = out.matrix.configs;
  const auto slot = [&](const SweepCase& c) {
    return Slot{c.shape_index, static_cast<std::size_t>(std::find(configs.begin(), configs.end(), c.config) - configs.begin())};
  };
  std::sort(out.cases.begin(), out.cases.end(), [&](const SweepCase& a, const SweepCase& b) { return slot(a) < slot(b); });
  return out;
}

}  // namespace morphcheck::reports
