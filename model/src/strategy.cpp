#include "morphcheck/model/strategy.hpp"

#include <algorithm>

#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::model {

std::vector<Side> faces_to_open(std::string_view sequence) {
  std::vector<Side> out;
  const organisms::Branches b = organisms::branches(sequence);
  for (Side side : organisms::kAllSides) {
    if (b[static_cast<int>(side)]) out.push_back(side);
  }
  return out;
}

std::string handover(const ProtocolDef& def, std::string_view sequence, Side side) {
  const organisms::Branches b = organisms::branches(sequence);
  int pick = static_cast<int>(side);
  if (def.mutation == Mutation::WrongBranch) {
    // The planted bug: hand over the next sibling branch that exists.
    for (int k = 1; k < organisms::kSideCount; ++k) {
      const int other = (pick + k) % organisms::kSideCount;
      if (b[other]) { pick = other; break; }
    }
  }
  return b[pick] ? organisms::handover_sequence(*b[pick]) : std::string{};
}

SingleEntryPlan SingleEntryPlan::of(const organisms::Tree& tree) {
  return {organisms::sorted_node_list(tree), organisms::recruitment_node_list(tree)};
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
