#include "morphcheck/model/strategy.hpp"

#include <algorithm>


namespace morphcheck::model {

namespace {

/// The branch of `sequence` that starts with `side`'s symbol, as a view.
std::array<std::string_view, organisms::kSideCount> branch_views(std::string_view sequence) {
  std::array<std::string_view, organisms::kSideCount> out{};
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (sequence[i] == '0') {
      if (--depth == 0) {
        for (Side side : organisms::kAllSides) {
          if (organisms::side_symbol(side) == sequence[start]) out[static_cast<int>(side)] = sequence.substr(start, i - start + 1);
        }
      }
    } else if (depth++ == 0) {
      start = i;
    }
  }
  return out;
}

}  // namespace

SideList faces_to_open(std::string_view sequence) {
  SideList out;
  const auto b = branch_views(sequence);
  for (Side side : organisms::kAllSides) {
    if (!b[static_cast<int>(side)].empty()) out.push_back(side);
  }
  return out;
}

std::string_view handover(const ProtocolDef& def, std::string_view sequence, Side side) {
  const auto b = branch_views(sequence);
  int pick = static_cast<int>(side);
  if (def.mutation == Mutation::WrongBranch) {
    // The planted bug: hand over the next sibling branch that exists.
    for (int k = 1; k < organisms::kSideCount; ++k) {
      const int other = (pick + k) % organisms::kSideCount;
      if (!b[other].empty()) { pick = other; break; }
    }
  }
  const std::string_view branch = b[pick];
  return branch.size() < 2 ? std::string_view{} : branch.substr(1, branch.size() - 2);
}

SingleEntryPlan SingleEntryPlan::of(const organisms::Tree& tree) {
  return {organisms::sorted_node_list(tree), organisms::recruitment_node_list(tree)};
}

SingleEntryPlan SingleEntryPlan::of_order(const organisms::Tree& tree, const std::vector<NodeId>& order) {
  SingleEntryPlan plan;
  plan.sorted = order;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const organisms::Node& node = tree.node(order[i]);
    plan.recruitment.push_back({node.parent, node.side_in_parent});
  }
  return plan;
}

SideList due_faces(const ProtocolDef& def, const SingleEntryPlan& plan, NodeId id, int count) {
  SideList out;
  if (def.mutation == Mutation::MissingTurnGuard) {
    for (const auto& r : plan.recruitment) {
      if (r.recruiter == id && std::find(out.begin(), out.end(), r.side) == out.end()) out.push_back(r.side);
    }
    return out;
  }
  const int index = count - 1;
  if (index >= 0 && index < static_cast<int>(plan.recruitment.size()) && plan.recruitment[index].recruiter == id) {
    out.push_back(plan.recruitment[index].side);
  }
  return out;
}

OrganismInfo info_for_child(int count_after_lock) { return {0, count_after_lock}; }

NodeId id_from_info(const ProtocolDef& def, const SingleEntryPlan& plan, const OrganismInfo& info) {
  const int n = static_cast<int>(plan.sorted.size());
  int index = info.count - 1;
  if (def.mutation == Mutation::IdOffByOne) index = info.count % n;
  if (index < 0 || index >= n) return organisms::kNoNode;
  return plan.sorted[index];
}

}  // namespace morphcheck::model
