#include "run_watchdog.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

namespace morphcheck::cli {

namespace {

enum class Fired : int { None, Interrupt, Time, Memory };

/// The engines take a few milliseconds to stop and then build their
/// reports: stopping them at nine tenths of the limit keeps the peak within it
/// (measured: docs/reliability.md, "Measurements").
constexpr std::uint64_t kStopAtTenths = 9;
/// The run also stops when the machine has less than 1/32 of its memory
/// available (looked at every 100 ms).
constexpr std::uint64_t kLowMemoryFraction = 32;
constexpr int kMachineLookEvery = 20;

}  // namespace

struct RunWatchdog::State {
  std::atomic<bool> stop{false};
  std::atomic<bool> done{false};
  std::atomic<int> fired{static_cast<int>(Fired::None)};
  std::thread thread;
};

std::uint64_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

namespace {

/// A line of /proc/meminfo ("MemAvailable:", "MemTotal:") in bytes, 0 if unknown.
std::uint64_t meminfo_bytes(const std::string& which) {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == which) return kib * 1024;
  }
  return 0;
}

/// The machine is nearly out of memory, whatever this run's limit: other
/// processes may have taken what was available when the run started, and
/// the kernel would kill the largest process, most likely this one.
bool machine_nearly_out_of_memory() {
  const std::uint64_t total = meminfo_bytes("MemTotal:");
  const std::uint64_t available = meminfo_bytes("MemAvailable:");
  return total != 0 && available < total / kLowMemoryFraction;
}

}  // namespace

std::uint64_t default_memory_limit() {
  // Nine tenths of what is available, beside what this process holds already.
  const std::uint64_t available = meminfo_bytes("MemAvailable:");
  return available == 0 ? 0 : resident_bytes() + available / 10 * 9;
}

RunWatchdog::RunWatchdog(const std::atomic<bool>* interrupt, double seconds, std::uint64_t max_rss_bytes)
    : state_(std::make_unique<State>()) {
  State* s = state_.get();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  s->thread = std::thread([s, interrupt, seconds, max_rss_bytes, deadline] {
    for (int look = 0; !s->done.load(); ++look) {
      Fired why = Fired::None;
      if (interrupt != nullptr && interrupt->load()) {
        why = Fired::Interrupt;
      } else if (seconds > 0 && std::chrono::steady_clock::now() >= deadline) {
        why = Fired::Time;
      } else if (max_rss_bytes > 0 && resident_bytes() >= max_rss_bytes / 10 * kStopAtTenths) {
        why = Fired::Memory;
      } else if (look % kMachineLookEvery == 0 && machine_nearly_out_of_memory()) {
        why = Fired::Memory;
      }
      if (why != Fired::None) {
        int none = static_cast<int>(Fired::None);
        s->fired.compare_exchange_strong(none, static_cast<int>(why));
        s->stop.store(true);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

RunWatchdog::~RunWatchdog() {
  state_->done.store(true);
  state_->thread.join();
}

const std::atomic<bool>* RunWatchdog::flag() const { return &state_->stop; }

void RunWatchdog::name_stop(std::string& incomplete_reason) const {
  if (incomplete_reason != "interrupted") return;
  switch (static_cast<Fired>(state_->fired.load())) {
    case Fired::Time: incomplete_reason = "time limit reached"; break;
    case Fired::Memory: incomplete_reason = "memory limit reached"; break;
    default: break;
  }
}

}  // namespace morphcheck::cli
