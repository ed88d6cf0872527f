#pragma once
// The memory limit as the search keeps it: every large buffer (visited-set
// tables, queues, successor buffers) is accounted before it is allocated, on
// top of a baseline (the process's resident memory when the search started,
// corrected from /proc as the search runs), and an allocation that would
// pass the limit is refused, which stops the search. Checking after the fact
// overshot by a whole level (+23% in issue 10).

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdio>

namespace morphcheck::checker::detail {

/// Resident memory of this process in bytes, or 0 when /proc is not there.
inline std::size_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0;
  unsigned long resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

/// The bytes of the buffer a vector moves to when `more` elements do not
/// fit its capacity (the old buffer is still there while it is copied), as
/// libstdc++ grows it; 0 when they fit.
template <class V>
std::size_t growth_bytes(const V& v, std::size_t more) {
  if (v.size() + more <= v.capacity()) return 0;
  return std::max(v.capacity() * 2, v.size() + more) * sizeof(typename V::value_type);
}

class MemoryBudget {
 public:
  /// limit 0: nothing is refused, the accounting still gives the peak.
  explicit MemoryBudget(std::size_t limit) : limit_(limit), baseline_(limit ? resident_bytes() : 0) {}

  bool limited() const { return limit_ != 0; }
  /// The process is past the limit already (an estimate first, then, near
  /// the limit, the resident memory itself).
  bool exhausted() const {
    return limit_ != 0 && baseline_ + used_.load() > ceiling() && resident_bytes() > ceiling();
  }

  /// Accounts `bytes` about to be allocated; false, and nothing accounted,
  /// when that would pass the limit. The accounting is an upper bound (it
  /// counts capacity not yet touched, and memory the allocator keeps after
  /// a free is counted again when reused), so only when it says no is the
  /// resident memory read: that costs a read of /proc, and only near the
  /// limit.
  bool reserve(std::size_t bytes) {
    if (limit_ != 0 && baseline_ + used_.load() + bytes > ceiling() && resident_bytes() + bytes > ceiling()) return false;
    note_peak(used_.fetch_add(bytes) + bytes);
    return true;
  }
  /// Accounts memory that is already allocated (never refused).
  void add(std::size_t bytes) { note_peak(used_.fetch_add(bytes) + bytes); }
  /// (Nothing to release touches nothing: the insert loop releases 0 bytes
  /// for almost every state, and an atomic write per state to a line every
  /// thread shares kept two threads no faster than one.)
  void release(std::size_t bytes) {
    if (bytes != 0) used_.fetch_sub(std::min(bytes, used_.load()));
  }

  /// Between levels, with no allocation in flight: what the process holds
  /// beyond the accounted buffers (allocator slack, the model, the heap
  /// left by an earlier run) joins the baseline, so it is counted too.
  void recalibrate() {
    if (limit_ == 0) return;
    const std::size_t rss = resident_bytes();
    if (rss > baseline_ + used_.load()) baseline_ = rss - used_.load();
  }

  std::size_t used() const { return used_.load(); }
  std::size_t peak() const { return peak_.load(); }

 private:
  void note_peak(std::size_t value) {
    std::size_t p = peak_.load();
    while (value > p && !peak_.compare_exchange_weak(p, value)) {}
  }

  /// What the accounting lets the process reach: the limit less a
  /// twentieth, for what it cannot see coming (a buffer that outgrows what
  /// was reserved for it is copied, old and new at once; the reports after
  /// the stop). Without it organism 2 at K = 4 peaked at 107-110% of 256 MiB.
  std::size_t ceiling() const { return limit_ - limit_ / 20; }

  std::size_t limit_;
  std::size_t baseline_;
  std::atomic<std::size_t> used_{0};
  std::atomic<std::size_t> peak_{0};
};

}  // namespace morphcheck::checker::detail
