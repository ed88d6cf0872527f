#pragma once
// The predicates behind the safety properties, evaluated on one state of the
// abstract model (and, for no-overlap, on one step). no-deadlock is a
// property of the transition relation and is decided by the engine.

#include <string>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::properties {

/// Facts about the target that the predicates use, computed once.
class Evaluator {
 public:
  explicit Evaluator(const model::AbstractModel& model);

  /// Bit p set when state d violates property p; `open` is the model's
  /// open-site mask for d. Properties outside `only` are not evaluated.
  PropertyMask state_violations(const model::Decoded& d, std::uint64_t open, PropertyMask only = kAllSafety) const;
  /// Bit p set when taking `step` in d violates p (robots only enter open
  /// sites; a lock closes only on a robot in docking pose).
  PropertyMask step_violations(const model::Decoded& d, std::uint64_t open, const model::Label& step) const;
  /// Why d (or the step) violates p, in one sentence for a trace.
  std::string explain(PropertyId p, const model::Decoded& d, std::uint64_t open, const model::Label* step) const;

 private:
  bool double_docking(const model::Decoded& d, std::string* why) const;
  bool overlap(const model::Decoded& d, std::string* why) const;
  bool bodies_overlap(const model::Decoded& d, std::string* why) const;
  bool shape_error(const model::Decoded& d, std::string* why) const;
  bool beacon_error(const model::Decoded& d, std::uint64_t open, std::string* why) const;

  const model::AbstractModel& m_;
  std::vector<bool> node_data_correct_;     // the robot at this node holds its own ID / subtree sequence
  std::vector<std::uint32_t> same_cell_;    // per node: other target nodes on its cell
  std::uint32_t on_socket_ = 0;             // target nodes on the socket's cell
  bool cells_can_clash_ = false;            // the target is not embeddable: overlap is possible
  bool all_data_correct_ = true;            // no node's precomputed ID or sequence is wrong
};

}  // namespace morphcheck::properties
