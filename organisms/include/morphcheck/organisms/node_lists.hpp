#pragma once
// The single-entry strategy's lists (paper §4.2, Listing 1).

#include <utility>
#include <vector>

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// One recruitment: the recruiting robot and the face it opens.
struct Recruitment {
  NodeId recruiter;
  Side side;
  friend bool operator==(const Recruitment&, const Recruitment&) = default;
};

/// The order in which robots join: a pre-order walk, back before left before
/// right. With pre-order ids this is 0, 1, ..., n-1.
std::vector<NodeId> sorted_node_list(const Tree& tree);

/// For each robot after the seed (in sortedNodeList order), who recruits it
/// and on which face: entry i recruits sortedNodeList[i + 1].
std::vector<Recruitment> recruitment_node_list(const Tree& tree);

}  // namespace morphcheck::organisms
