#pragma once
// `check --replay` and `sweep --replay`: every counterexample found is
// replayed in Box2D (seed 1, sim/replay.hpp), and the command reports how
// many reproduced, plainly and with named settings. The verdicts and exit codes do not change: the
// replay is evidence beside them, not a verdict.
#include <mutex>
#include <string>
#include <vector>

#include "morphcheck/reports/trace.hpp"

namespace morphcheck::cli {

class ReplayTally {
 public:
  /// Replays one counterexample; returns a line for the text report. Thread-safe.
  std::string replay(const reports::Trace& trace, const std::string& what);
  int replayed() const;
  int reproduced() const;   // plainly, the controller as `simulate` runs it
  int reproduced_with_settings() const;   // with a named setting or an injected fault
  /// "replay: 2 of 3 counterexamples reproduced (67%), 1 more with named settings".
  std::string summary() const;
  /// {"replayed": n, "reproduced": k, "rate": k/n, "outcomes": [...]} as JSON text.
  std::string json() const;

 private:
  mutable std::mutex mutex_;
  int replayed_ = 0;
  int reproduced_ = 0;
  int reproduced_named_ = 0;
  std::vector<std::string> outcomes_;   // JSON objects
};

}  // namespace morphcheck::cli
