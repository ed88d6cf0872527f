#pragma once
// The footprint of a step: what of a state a step of the abstract model at
// one site reads and writes, and the values a step leaves there. The
// tabulation (tabulate.cpp) keys the model's steps by it, the emitter
// (emit.cpp) turns each key into a Promela guard and each effect into
// assignments, and the trail reader (trail.cpp) finds the model's step a
// SPIN step stands for by it.

#include <cstdint>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::promela::detail {

using Values = std::vector<std::int64_t>;

/// Where each state variable of the Promela model sits in a key or an
/// effect, per site s (the label's site of a step).
class Footprint {
 public:
  explicit Footprint(const model::AbstractModel& m);

  /// The sites a step at site s may read or write: s, the faces of its
  /// recruiter and the recruiter's own site, the faces of the node that
  /// docks at s (ReceiveInfo opens them).
  const std::vector<int>& sites(int s) const { return sites_[static_cast<std::size_t>(s)]; }
  int slots() const { return slots_; }
  /// Single entry, paper, bus-loss: the state keeps robots' sync bits, and
  /// the flood that sets them reads which robots are informed.
  bool tracks_sync() const { return tracks_sync_; }
  /// Target nodes without a site: the organism can never be complete.
  int target_nodes() const { return target_nodes_; }

  /// Key: codes of sites(s), the free slots' codes, docked-node mask,
  /// count, then (tracks_sync) the sync mask and the informed-node mask.
  Values key(const model::Decoded& d, int s) const;
  /// Effect: the values of the same variables after the step, then the change of the number of
  /// informed nodes and of robots locked off target (the run's end, kept
  /// as two counters), then the step's and the successor's property bits.
  /// Throws if the step changed a site outside sites(s).
  Values effect(const model::Decoded& before, const model::Decoded& after, int s, properties::PropertyMask step_bits,
                properties::PropertyMask state_bits) const;

  /// The counters of the run's end for a state.
  int informed(const model::Decoded& d) const;
  int off_target(const model::Decoded& d) const;
  std::uint32_t informed_mask(const model::Decoded& d) const;
  /// Sites of the model.
  int site_count() const { return static_cast<int>(sites_.size()); }

 private:
  const model::AbstractModel& m_;
  std::vector<std::vector<int>> sites_;
  int slots_ = 0;
  bool tracks_sync_ = false;
  int target_nodes_ = 0;  // non-seed nodes, or 255 when some node has no site
};

}  // namespace morphcheck::promela::detail
