#pragma once
// SIGINT and SIGTERM during a check, sweep or simulation: the first one
// asks the work to stop like a limit (verdicts incomplete, statistics,
// reports and traces still written); a second one gets the default action
// and ends the process at once. The signals are blocked in every thread and
// taken by one watcher thread, so no library's handler can swallow them.

#include <atomic>
#include <memory>

namespace morphcheck::cli {

class InterruptGuard {
 public:
  /// Blocks the signals in the calling thread (and so in the threads it
  /// starts) and starts the watcher; the old mask comes back on destruction.
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Set once a signal arrived (for CheckDef::stop).
  static const std::atomic<bool>* flag();

 private:
  struct Watcher;
  std::unique_ptr<Watcher> watcher_;
};

}  // namespace morphcheck::cli
