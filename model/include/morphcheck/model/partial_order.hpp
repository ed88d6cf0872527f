#pragma once
// Partial-order reduction for the abstract model: which enabled steps of a
// state may stand for all of them (an ample set). The model knows which
// steps read and write which parts of a state (a site's record, the free
// robots heading for a site, the organism's docked set, the world's cells),
// so it proposes the ample sets; the engine adds the cycle proviso
// (checker/transition_system.hpp, docs/checker.md "Partial-order reduction").
//
// A candidate is the set of every enabled step of one *cluster* of sites:
// a site joined with every site whose approach or docking cell is also a
// cell of its own (bodies there occlude, block and are pushed across
// sites), and with crosstalk with its recruiter's other faces. A cluster qualifies in a state only when nothing
// outside it can, on any path, write what its steps read or read what they
// write; docs/checker.md lists the conditions and why each is needed.

#include <cstdint>
#include <string>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::model {

class PartialOrder {
 public:
  explicit PartialOrder(const AbstractModel& model);

  /// Why this instance never reduces (its model has a feature the argument
  /// does not cover), or empty.
  const std::string& unsupported() const { return unsupported_; }
  /// The clusters of sites, each as a mask of sites.
  const std::vector<std::uint64_t>& clusters() const { return cluster_sites_; }

  /// The candidate ample sets of state d, best (fewest steps) first, each as
  /// indices into `labels`; `successors` holds the successor of each label,
  /// words() words each, in the same order. Every candidate meets C0-C2 of
  /// docs/checker.md; the caller applies the cycle proviso (C3). No
  /// candidate: expand fully.
  void candidates(const Decoded& d, std::uint64_t open, const std::vector<Label>& labels,
                  const std::vector<std::uint64_t>& successors, std::vector<std::vector<int>>& out) const;

 private:
  /// The cluster a step belongs to, or -1 for a step no cluster may take
  /// into an ample set (locks, docking, joining, deciding, new arrivals).
  int cluster_of_step(const Label& label) const;
  /// The cluster may reduce in d (conditions on the state, not on its steps).
  bool cluster_qualifies(const Decoded& d, std::uint64_t open, int cluster) const;
  /// The step from d to `next` writes only what its cluster owns.
  bool writes_inside(const Decoded& d, const std::uint64_t* next, int cluster) const;
  /// open_sites_for, memoised per thread.
  std::uint64_t open_for(std::uint32_t docked) const;

  const AbstractModel& m_;
  std::string unsupported_;
  std::vector<int> cluster_of_site_;
  std::vector<std::uint64_t> cluster_sites_;
  /// Per cluster: the target nodes that dock at sites outside it.
  std::vector<std::uint32_t> docks_elsewhere_;
};

}  // namespace morphcheck::model
