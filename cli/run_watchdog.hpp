#pragma once
// The limits of a whole run, kept from outside the engines: a thread that
// every 5 ms looks at the signal flag, the deadline and the process's
// resident memory, and raises the stop flag the engines already poll. The
// explicit search keeps its limits itself; this is what makes the Z3
// engine (whose queries know no memory or total-time budget), the combined
// engine and the liveness graph keep them too, and what lets a run end
// `incomplete` before the kernel kills it.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace morphcheck::cli {

class RunWatchdog {
 public:
  /// seconds 0: no deadline; max_rss_bytes 0: no memory limit.
  RunWatchdog(const std::atomic<bool>* interrupt, double seconds, std::uint64_t max_rss_bytes);
  ~RunWatchdog();
  RunWatchdog(const RunWatchdog&) = delete;
  RunWatchdog& operator=(const RunWatchdog&) = delete;

  /// For CheckDef::stop and SymbolicDef::stop.
  const std::atomic<bool>* flag() const;
  /// An engine stopped by the flag says "interrupted"; this puts the limit
  /// that raised it in its place ("time limit reached", "memory limit reached").
  void name_stop(std::string& incomplete_reason) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Resident memory of this process, from /proc/self/statm (0 if unknown).
std::uint64_t resident_bytes();
/// What a run may use when no --max-memory is given: most of what the
/// machine has available now, so that the run stops `incomplete` rather
/// than being killed (0 if unknown). Since other processes may take memory
/// meanwhile, the watchdog also stops any run when the machine has less
/// than 1/32 of its memory available.
std::uint64_t default_memory_limit();

}  // namespace morphcheck::cli
