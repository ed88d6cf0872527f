#pragma once
// A one-line progress bar on stderr for long sweeps. It stays silent for the
// first second, so quick runs print nothing, and it is only drawn where a
// person watches (stderr is a terminal) unless forced.

#include <chrono>
#include <cstdint>
#include <string>

namespace morphcheck::cli {

enum class ProgressMode { Auto, Always, Never };

class ProgressBar {
 public:
  ProgressBar(std::string what, std::uint64_t total, ProgressMode mode);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Cheap to call often: it redraws at most ten times a second.
  void update(std::uint64_t done);
  /// Erases the bar (if it was drawn).
  void finish();

 private:
  std::string what_;
  std::uint64_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace morphcheck::cli
