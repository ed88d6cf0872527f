#pragma once
// What both trail readers share (trail.cpp for the tables export,
// rules_trail.cpp for the rules export): follow the `MC <id>` lines that
// `spin -t` prints, one d_step each, on the explicit model from its initial
// state; the reader says which of the model's successors a step is. Then
// name the property the trail ends in, as the explicit evaluator sees it.

#include <functional>
#include <string>
#include <vector>

#include "morphcheck/promela/export.hpp"

namespace morphcheck::promela::detail {

/// One successor of the current state, with what it violates.
struct TrailCandidate {
  std::vector<std::uint64_t> state;
  model::Decoded decoded;
  model::Label label;
  properties::PropertyMask step_bits = 0;   // safety properties the step violates
  properties::PropertyMask state_bits = 0;  // safety properties the successor violates
};

/// Given the `spin -t` line number, the step's id, the current state (words
/// and decoded) and its successors, returns the index of the successor the
/// step leads to, or throws ExportError naming the line.
using PickStep = std::function<std::size_t(int line, std::size_t id, const std::vector<std::uint64_t>& state,
                                           const model::Decoded& decoded, const std::vector<TrailCandidate>& successors)>;

ImportedTrail walk_trail(const checker::ProtocolSystem& system, const std::string& spin_output,
                         properties::PropertyMask properties, const PickStep& pick);

}  // namespace morphcheck::promela::detail
