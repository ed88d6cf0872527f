#pragma once
// The result of `morphcheck check`: a line per property and statistics for a
// person, or one versioned JSON object for a tool.

#include <string>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/result.hpp"

namespace morphcheck::reports {

inline constexpr const char* kCheckFormat = "morphcheck-check";
inline constexpr int kCheckVersion = 1;

struct CheckContext {
  std::string shape;       // as the user named it
  int threads = 1;
  /// When set, printed instead of the explicit search's statistics line
  /// (the Z3 engine stores no states; check_z3.cpp says what it did).
  std::string stats_line;
  /// When set, the header's K instead of the instance's: "any" for the Z3
  /// engine's proofs for every K (its counterexamples have their own K).
  std::string k_label;
};

std::string check_to_text(const checker::ProtocolSystem& system, const checker::CheckResult& result,
                          const CheckContext& context);
std::string check_to_json(const checker::ProtocolSystem& system, const checker::CheckResult& result,
                          const CheckContext& context);
/// 0 all hold, 1 a violation, 3 incomplete (a violation wins over incomplete).
int exit_code_for(const checker::CheckResult& result);

}  // namespace morphcheck::reports
