#pragma once
// The mirror automorphism of a self-mirror instance (docs/checker.md,
// "Mirror symmetry reduction"): the reflection x -> -x of the grid about the
// axis through the seed and the power socket, on the model's states. A
// shape equal to its own mirror image (organisms/mirror.hpp) has a node map
// nu that swaps every left subtree with the right one of its mirror node;
// it sends site (r, side) to site (nu(r), mirrored side), each site record
// to that site unchanged (a face's status, beacon, messages in flight and
// child phase name no side), and each free robot's record to the same
// record at the mirrored site (counter abstraction: the codes are sorted
// again). Under multiple entries that map takes steps to steps and keeps
// every property; single entry's order takes left before right, so it
// does not apply there (and the map says why).

#include <cstdint>
#include <string>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::model {

class MirrorMap {
 public:
  /// The map for `model`'s instance. When it is not an automorphism of the
  /// model (or is the identity), `unsupported()` says why and `apply` must
  /// not be called.
  explicit MirrorMap(const AbstractModel& model);

  /// Empty when the map applies; else the reason, in a sentence.
  const std::string& unsupported() const { return why_not_; }
  /// Writes the mirror image of `state` into `out` (model.words() words).
  /// An involution: applying it twice gives the state back.
  void apply(const std::uint64_t* state, std::uint64_t* out) const;

  /// The node that is the mirror image of `node` (an automorphism of the
  /// target tree), and the site that is the mirror image of site `s`.
  NodeId node(NodeId node) const { return node_[node]; }
  int site(int s) const { return site_[static_cast<std::size_t>(s)]; }
  /// The free-robot code of the same record at the mirrored site.
  std::uint16_t free_code(std::uint16_t code) const { return free_[code]; }

 private:
  const AbstractModel& model_;
  std::string why_not_;
  std::vector<NodeId> node_;
  std::vector<int> site_;
  std::vector<std::uint16_t> free_;
};

/// The target tree's mirror node map (left subtrees swapped with right ones
/// at mirror nodes), or an empty vector when the tree is not its own mirror
/// image.
std::vector<NodeId> mirror_node_map(const organisms::Tree& tree);

}  // namespace morphcheck::model
