#pragma once
// The abstract protocol model with its safety properties, as a
// TransitionSystem the engines can explore.

#include "morphcheck/checker/transition_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/partial_order.hpp"
#include "morphcheck/properties/evaluate.hpp"

namespace morphcheck::checker {

class ProtocolSystem final : public TransitionSystem {
 public:
  explicit ProtocolSystem(const model::AbstractModel& model);

  int words() const override { return model_.words(); }
  int word_bits(int word) const override { return model_.word_bits(word); }
  void initial_state(std::uint64_t* out) const override { model_.initial_state(out); }
  std::unique_ptr<Expander> make_expander() const override;
  PropertyMask properties() const override { return properties::kAllSafety; }
  PropertyMask deadlock_property() const override { return properties::bit(properties::PropertyId::NoDeadlock); }
  std::string reduction_unsupported() const override { return partial_order_.unsupported(); }
  // Liveness hooks (checker/liveness.hpp), in protocol_system_liveness.cpp.
  bool is_goal(const std::uint64_t* state) const override;
  std::uint32_t fairness_class(std::uint64_t label) const override;
  std::uint32_t round_weight(const std::uint64_t* source, std::uint64_t label,
                             const std::uint64_t* target) const override;

  const model::AbstractModel& model() const { return model_; }
  const properties::Evaluator& evaluator() const { return evaluator_; }
  const model::PartialOrder& partial_order() const { return partial_order_; }

 private:
  const model::AbstractModel& model_;
  properties::Evaluator evaluator_;
  model::PartialOrder partial_order_;
};

}  // namespace morphcheck::checker
