#pragma once
// The result of `morphcheck check --free-robots any`: per property, whether
// it holds for every K, is violated at a concrete K, or is inconclusive
// (the capped model violates it, no concrete K tried does); for a person,
// or one versioned JSON object for a tool (its own format: the verdicts
// and the runs behind them differ from a concrete check's).

#include <string>

#include "morphcheck/checker/any_k.hpp"
#include "morphcheck/reports/check_report.hpp"

namespace morphcheck::reports {

inline constexpr const char* kAnyKFormat = "morphcheck-check-any-k";
inline constexpr int kAnyKVersion = 1;

std::string any_k_to_text(const checker::AnyKResult& result, const CheckContext& context);
std::string any_k_to_json(const checker::AnyKResult& result, const CheckContext& context);
/// 0 every property holds for every K, 1 a violation at a concrete K,
/// 3 otherwise (inconclusive or incomplete: never a pass).
int exit_code_for(const checker::AnyKResult& result);

}  // namespace morphcheck::reports
