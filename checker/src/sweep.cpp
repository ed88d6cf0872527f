#include "morphcheck/checker/sweep.hpp"

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace morphcheck::checker {

std::string config_name(const SweepConfig& c) {
  return fmt::format("{}/{}/{}/k{}/{}", c.strategy, c.variant, c.world, c.free_robots, c.faults);
}

std::string_view to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::Holds: return "holds";
    case CaseStatus::Violated: return "violated";
    case CaseStatus::Incomplete: return "incomplete";
    case CaseStatus::Condemned: return "condemned";
    case CaseStatus::Error: return "error";
  }
  return "?";
}

std::optional<CaseStatus> parse_case_status(std::string_view word) {
  for (CaseStatus s : {CaseStatus::Holds, CaseStatus::Violated, CaseStatus::Incomplete, CaseStatus::Condemned,
                       CaseStatus::Error}) {
    if (to_string(s) == word) return s;
  }
  return std::nullopt;
}

bool same_outcome(const SweepCase& a, const SweepCase& b) {
  return a.shape_index == b.shape_index && a.sequence == b.sequence && a.robots == b.robots && a.config == b.config &&
         a.status == b.status && a.verdicts == b.verdicts && a.property == b.property && a.reason == b.reason &&
         a.trace_file == b.trace_file && a.states == b.states && a.mirror_of == b.mirror_of &&
         a.stopped_when_decided == b.stopped_when_decided && a.states_up_to_mirror == b.states_up_to_mirror;
}

std::vector<std::size_t> shard_of(std::size_t count, std::size_t index, std::size_t shards) {
  std::vector<std::size_t> out;
  for (std::size_t i = index; i < count; i += shards) out.push_back(i);
  return out;
}

void run_pool(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
              const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      if (failed) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      std::lock_guard lock(mutex);
      if (done) done(i);
    }
  };
  const int n = std::max(1, jobs);
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace morphcheck::checker
