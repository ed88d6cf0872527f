#pragma once
// The physical monitors `simulate` runs in every run (docs/simulation.md,
// "Physical monitors"): no-double-docking and no-overlap judged on bodies,
// latches and welds after every control period. The exclusive world makes
// both true by construction in the abstract model (`check` says "holds: by
// the exclusive world's occupancy"); here they can fail.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morphcheck/sim/ids.hpp"

namespace morphcheck::sim {

class Experiment;

/// A violation, reported when it starts (one that lasts is reported once).
struct PhysicalViolation {
  double time_s = 0.0;
  int cycle = 0;
  std::string property;           // no-double-docking or no-overlap
  std::vector<BodyId> robots;     // the bodies concerned (the socket among them for an overlap with it)
  std::string what;
};

class PhysicalMonitor {
 public:
  explicit PhysicalMonitor(const Experiment& experiment);
  ~PhysicalMonitor();
  PhysicalMonitor(const PhysicalMonitor&) = delete;
  PhysicalMonitor& operator=(const PhysicalMonitor&) = delete;

  /// Call after every Experiment::step().
  void observe();
  const std::vector<PhysicalViolation>& violations() const;
  std::uint64_t periods_checked() const;
  /// How deep two outlines may interpenetrate before no-overlap fails (metres).
  double overlap_tolerance_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphcheck::sim
