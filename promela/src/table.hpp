#pragma once
// The tabulated model: what emit.cpp turns into Promela text.

#include <cstdint>
#include <string>
#include <vector>

#include "footprint.hpp"
#include "morphcheck/promela/export.hpp"

namespace morphcheck::promela::detail {

struct Table {
  std::vector<Entry> entries;              // in the order of first occurrence (deterministic)
  Values initial;                          // the initial state's key at site 0 (every variable's start value)
  std::vector<std::int64_t> initial_sites; // every site's initial code
  properties::PropertyMask initial_violations = 0;
  std::uint64_t states = 0;
  std::uint64_t transitions = 0;
  std::uint64_t final_states = 0;
  std::uint64_t deadlocks = 0;
  int max_free_code = 0;
};

std::string emit_promela(const model::AbstractModel& m, const Footprint& fp, const Table& t, const ExportDef& def);
std::string emit_map(const Table& t, const ExportDef& def);

}  // namespace morphcheck::promela::detail
