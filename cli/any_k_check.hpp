#pragma once
// `check --free-robots any`: the any-K run of check (checker/any_k.hpp) for
// each strategy asked for, its reports and its counterexample file.

#include <optional>
#include <string>
#include <vector>

#include "morphcheck/checker/check_def.hpp"
#include "morphcheck/model/instance.hpp"
#include "morphcheck/organisms/shape.hpp"

namespace morphcheck::cli {

class RunWatchdog;

struct AnyKCheckOptions {
  int cap = 0;                // 0: the default cap
  int max_k = 0;              // 0: cap + 1
  bool json = false;
  bool print_trace = false;
  std::string trace_file;
  /// Names the limit that stopped a search (run_watchdog.hpp); may be null.
  const RunWatchdog* watchdog = nullptr;
};

/// Reads `--free-robots`: "any" gives nullopt, a number gives that K (the
/// model checks its range); throws InputError for anything else.
std::optional<int> parse_free_robots(const std::string& word);

/// One instance per strategy (free robots ignored); returns the exit code.
int run_any_k_check(const organisms::Shape& shape, const std::vector<model::Instance>& instances,
                    const checker::CheckDef& def, const AnyKCheckOptions& options);

}  // namespace morphcheck::cli
