#pragma once
// Runs SPIN on an exported model in a fresh directory: `spin -a`, pan
// compiled with -O1 (the tests want a fast compile, not a fast search),
// a full search, and what it found, read from pan's report.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace morphcheck::testing {

/// Empty when spin and a C compiler are on PATH; else what is missing.
std::string spin_missing();

struct SpinResult {
  std::uint64_t stored = 0;           // "states, stored"
  std::uint64_t transitions = 0;      // "transitions (= stored+matched)"
  int errors = 0;
  std::set<std::string> violated;     // assertion names, and "no-deadlock" for an invalid end state
  std::string report;                 // pan's output
  std::filesystem::path dir;          // where model.pml, pan and any trail are
};

/// Writes `promela` as model.pml under a new temporary directory and runs
/// a full search (-c0: past every error, so every property is decided),
/// or with `pan_options` instead of -c0 (e.g. -c1: stop at the first error, write the trail). Throws std::runtime_error when a tool fails.
SpinResult run_spin(const std::string& promela, const std::string& pan_options = "");

/// Runs a shell command, returns its exit status and stdout+stderr.
int run_shell(const std::string& command, std::string& output);

}  // namespace morphcheck::testing
