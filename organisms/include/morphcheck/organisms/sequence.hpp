#pragma once
// The symbol sequence over {B, L, R, 0}: parsing with positioned errors, and
// the branch operations the multiple-entries strategy uses (paper §4.3).

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

/// Robots in one organism at most: node ids, bit masks and state fields are
/// sized for it.
inline constexpr std::size_t kMaxRobots = 32;

/// Bad input text: what was wrong and where (1-based column in the text).
class ParseError : public std::runtime_error {
 public:
  ParseError(std::size_t column, const std::string& what);
  std::size_t column() const { return column_; }
 private:
  std::size_t column_;
};

/// Parses a sequence into a tree; throws ParseError on an unknown symbol, an
/// unbalanced '0', trailing text, or more than max_robots robots.
Tree parse_sequence(std::string_view text, std::size_t max_robots = kMaxRobots);

/// The (up to) three branches of a sequence: the root's back, left and right
/// subtrees, each written with its leading symbol and closing '0'.
using Branches = std::array<std::optional<std::string>, kSideCount>;
Branches branches(std::string_view sequence);

/// What a recruiter hands the child it docked on a branch: the branch with
/// its first and last symbol removed (possibly empty).
std::string handover_sequence(std::string_view branch);

}  // namespace morphcheck::organisms
