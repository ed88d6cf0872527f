#pragma once
// `check --free-robots any`: the safety properties for every number K of
// free robots at once. The capped model (Instance::free_cap, the counter
// abstraction with each local state's count capped at c) covers every
// K >= c; the ordinary engine covers K = 1..c-1 exactly. A violation of the
// capped model may be an artefact of the abstraction, so it is checked
// again by the ordinary engine at concrete K = c..max_k: reproduced, it is
// a violation at that K; not reproduced, the property is inconclusive,
// never holds (docs/checker.md, "Any K").

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::checker {

/// The cap used when none is given: 2 is the smallest that keeps every
/// guard exact (every count is compared with 2 at most).
inline constexpr int kDefaultFreeCap = 2;

enum class AnyKVerdict { Holds, Violated, Inconclusive, Incomplete };
std::string_view to_string(AnyKVerdict v);

struct AnyKDef {
  int cap = kDefaultFreeCap;
  /// The largest concrete K a violation of the capped model is checked
  /// again at; 0: cap + 1 (at most model::kMaxFreeRobots).
  int max_k = 0;
};

/// One run of the ordinary engine at a concrete K, with its model (a
/// counterexample is read against it).
struct ConcreteRun {
  int k = 0;
  std::unique_ptr<model::AbstractModel> model;
  std::unique_ptr<ProtocolSystem> system;
  CheckResult result;
};

struct AnyKOutcome {
  int property = 0;                    // bit index in PropertyMask
  AnyKVerdict verdict = AnyKVerdict::Incomplete;
  Verdict capped = Verdict::Incomplete;  // the capped model's verdict (for K >= cap)
  int k = 0;                           // with Violated: the concrete K that violates it
  const ConcreteRun* witness = nullptr;  // with Violated: the run whose counterexample shows it
  std::vector<int> k_tried;            // the concrete K checked for this property, in order
  std::vector<int> k_incomplete;       // of those, the ones whose search stopped at a limit
};

struct AnyKResult {
  int cap = kDefaultFreeCap;
  int max_k = 0;
  std::unique_ptr<model::AbstractModel> capped_model;
  std::unique_ptr<ProtocolSystem> capped_system;
  CheckResult capped;                  // the capped model's search
  std::vector<std::unique_ptr<ConcreteRun>> concrete;  // in order of K
  std::vector<AnyKOutcome> outcomes;   // one per requested property, in bit order
};

/// `base` is the instance with everything but the free robots; def's
/// properties must be safety properties. A time limit in def is shared by
/// every run. Throws model::ModelError for an instance the model cannot hold.
AnyKResult check_any_k(const model::Instance& base, const CheckDef& def, const AnyKDef& any);

}  // namespace morphcheck::checker
