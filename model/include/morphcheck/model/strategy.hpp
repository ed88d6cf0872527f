#pragma once
// The organism-level rules of the two recruitment strategies: which faces a
// robot opens and what it hands a newly docked child (paper Algorithms 2, 4).

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/model/protocol.hpp"
#include "morphcheck/organisms/node_lists.hpp"
#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::model {

using organisms::NodeId;
using organisms::Side;

/// At most one face per side, without a heap allocation: the checker asks
/// for every robot in every state.
struct SideList {
  std::array<Side, organisms::kSideCount> side{};
  std::uint8_t count = 0;
  void push_back(Side s) { side[count++] = s; }
  const Side* begin() const { return side.data(); }
  const Side* end() const { return side.data() + count; }
  bool empty() const { return count == 0; }
  std::size_t size() const { return count; }
  bool contains(Side s) const { return std::find(begin(), end(), s) != end(); }
  friend bool operator==(const SideList& a, const SideList& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
};

// --- multiple entries -------------------------------------------------------

/// The faces a robot holding `sequence` opens: one per branch (Algorithm 4,
/// lines 2-7).
SideList faces_to_open(std::string_view sequence);
/// The sequence handed to the child docked on `side`: its branch with the
/// first and last symbol removed. A view into `sequence` (empty if there is
/// no such branch), so handing over allocates nothing.
std::string_view handover(const ProtocolDef& def, std::string_view sequence, Side side);

// --- single entry -----------------------------------------------------------

/// What every robot stores: the two lists of paper §4.2. Robot IDs are the
/// target's node ids.
struct SingleEntryPlan {
  std::vector<NodeId> sorted;                          // sortedNodeList
  std::vector<organisms::Recruitment> recruitment;     // recruitmentNodeList
  static SingleEntryPlan of(const organisms::Tree& tree);
  /// The plan for another assembly order (organisms/assembly_order.hpp):
  /// robots join in `order`, each recruited by its parent; the caller has
  /// checked it is one (seed first, parent before child).
  static SingleEntryPlan of_order(const organisms::Tree& tree, const std::vector<NodeId>& order);
};

/// Organism information a recruiter hands its new child.
struct OrganismInfo {
  int organism_index = 0;
  int count = 0;        // robots in the organism, the child included
};

/// The faces robot `id` must open when it counts `count` robots in the
/// organism (Algorithm 2, line 5): entry count - 1 of recruitmentNodeList.
SideList due_faces(const ProtocolDef& def, const SingleEntryPlan& plan, NodeId id, int count);
/// The info a recruiter sends after the lock, its own count already raised.
OrganismInfo info_for_child(int count_after_lock);
/// The ID a newcomer takes from the info it received.
NodeId id_from_info(const ProtocolDef& def, const SingleEntryPlan& plan, const OrganismInfo& info);

}  // namespace morphcheck::model
