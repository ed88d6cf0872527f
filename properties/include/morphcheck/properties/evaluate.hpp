#pragma once
// The predicates behind the safety properties, evaluated on one state of the
// abstract model (and, for no-overlap, on one step). no-deadlock is a
// property of the transition relation and is decided by the engine.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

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
  /// Why the robot docked at site s (ChildPhase::Misinformed) holds another node's ID.
  std::string misinformed(const model::Decoded& d, int s) const;
  bool beacon_error(const model::Decoded& d, std::uint64_t open, std::string* why) const;
  // The same two verdicts, without the why, from per-site tables of the
  // site codes (the search asks for them in every state it expands).
  bool shape_error_by_table(const model::Decoded& d) const;
  bool beacon_error_by_table(const model::Decoded& d, std::uint64_t open) const;
  void build_site_tables();

  const model::AbstractModel& m_;
  std::vector<bool> node_data_correct_;     // the robot at this node holds its own ID / subtree sequence
  std::vector<std::uint32_t> same_cell_;    // per node: other target nodes on its cell
  std::uint32_t on_socket_ = 0;             // target nodes on the socket's cell
  bool cells_can_clash_ = false;            // the target is not embeddable: overlap is possible
  bool all_data_correct_ = true;            // no node's precomputed ID or sequence is wrong
  std::size_t site_codes_ = 0;
  // [site * site_codes_ + code]: shape_error's verdict for that site alone
  std::vector<std::uint8_t> shape_error_at_;
  // [site * site_codes_ + code]: kBeaconOff, kBeaconWrong (wrong whatever
  // else holds) or kBeaconOn (wrong unless the site is open and, in single
  // entry, its turn)
  std::vector<std::uint8_t> beacon_at_;
};

}  // namespace morphcheck::properties
