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

}  // namespace morphcheck::testing
