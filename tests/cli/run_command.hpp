#pragma once
// Runs the built morphcheck binary (MORPHCHECK_BINARY, set by
// morphcheck_add_test) and captures what it prints and how it exits.

#include <string>
#include <vector>

namespace morphcheck::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;                    // stdout
  std::string err;                    // stderr
};

/// Arguments are passed without a shell, so they need no quoting.
CommandResult run_morphcheck(const std::vector<std::string>& args);

/// The same with standard output sent to `stdout_path` (e.g. /dev/full;
/// `out` stays empty), or closed when it is empty.
CommandResult run_morphcheck_with_stdout(const std::vector<std::string>& args, const std::string& stdout_path);

}  // namespace morphcheck::testing
