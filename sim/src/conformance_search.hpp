#pragma once
// Internal to the conformance monitor: the bounded search over the abstract
// model's successors for a path from the states consistent with what was
// seen before to a state that shows what is seen now.
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "conformance_abstraction.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/label.hpp"

namespace morphcheck::sim::conformance {

struct SearchLimits {
  int max_steps = 4;
  std::size_t max_states = 20000;  // states visited in one search; beyond it gives up
  std::function<bool(const model::Label&)> omit;
  /// Receives every step enabled in the states searched from (packed labels; nullptr: nobody).
  std::unordered_set<std::uint64_t>* offered = nullptr;
};

struct SearchResult {
  /// The states at the smallest depth that show the observation (empty: none within max_steps).
  std::vector<model::StateWords> matched;
  /// One path to matched[0]: the label of each step and the acting free robot's record (nullptr: the organism's).
  std::vector<std::pair<model::Label, const model::FreeRobot*>> witness;
  bool gave_up = false;  // max_states reached before max_steps
  std::string limitation; // the model could not represent a successor (model::ModelLimitation)
};

/// The model's paths from one set of states, explored level by level as
/// far as asked and kept: the changes a run makes while the model has not
/// caught up are all searched from the same states.
class Explorer {
 public:
  Explorer(const model::AbstractModel& m, const std::vector<model::StateWords>& from, SearchLimits limits);
  /// The states at the smallest depth (at most max_steps) that show `o`, and one path to them.
  SearchResult find(const Observation& o);

 private:
  struct Node {
    model::StateWords words{};
    int parent = -1;
    std::uint64_t label = 0;
  };
  struct WordsHash {
    std::size_t operator()(const model::StateWords& w) const;
  };
  /// Adds the next level; false when the state limit was reached.
  bool expand();

  const model::AbstractModel& m_;
  SearchLimits limits_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> level_start_;  // level d starts at nodes_[level_start_[d]]; one more entry ends the last
  std::unordered_map<model::StateWords, int, WordsHash> seen_;
  bool gave_up_ = false;
  std::string limitation_;
};

}  // namespace morphcheck::sim::conformance
