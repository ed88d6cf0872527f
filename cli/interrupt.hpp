#pragma once
// SIGINT and SIGTERM during a check: the first one asks the search to stop
// like a limit (verdicts incomplete, statistics and traces still printed);
// the handler is installed with SA_RESETHAND, so a second signal gets the
// default action and ends the process at once.

#include <atomic>

namespace morphcheck::cli {

class InterruptGuard {
 public:
  /// Installs the handlers; the previous ones come back on destruction.
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Set once a signal arrived (for CheckDef::stop).
  static const std::atomic<bool>* flag();
};

}  // namespace morphcheck::cli
