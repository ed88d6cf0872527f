#include "morphcheck/organisms/sequence.hpp"

#include <fmt/format.h>

#include <vector>

namespace morphcheck::organisms {

ParseError::ParseError(std::size_t column, const std::string& what)
    : std::runtime_error(what), column_(column) {}

namespace {

std::optional<Side> side_of_symbol(char c) {
  switch (c) {
    case 'B': return Side::Back;
    case 'L': return Side::Left;
    case 'R': return Side::Right;
    default: return std::nullopt;
  }
}

std::string printable(char c) {
  if (c >= 0x21 && c <= 0x7e) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02x}", static_cast<unsigned char>(c));
}

}  // namespace

Tree parse_sequence(std::string_view text, std::size_t max_robots) {
  Tree tree;
  // Open edges, innermost last: the node each '0' closes.
  std::vector<NodeId> open{Tree::root()};
  // The last side used below each open node: children must come in the order
  // back, left, right, each at most once, for the text to be canonical.
  std::vector<int> last_side{-1};
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const std::size_t column = i + 1;
    if (c == '0') {
      if (open.size() == 1) {
        throw ParseError(column, fmt::format("unbalanced '0' at column {}: no open branch to close", column));
      }
      open.pop_back();
      last_side.pop_back();
      continue;
    }
    const auto side = side_of_symbol(c);
    if (!side) {
      throw ParseError(column, fmt::format("unknown symbol {} at column {}: expected B, L, R or 0", printable(c), column));
    }
    const NodeId parent = open.back();
    const int s = static_cast<int>(*side);
    if (tree.child(parent, *side) != kNoNode) {
      throw ParseError(column, fmt::format("'{}' at column {}: robot {} already has a {} child", c, column,
                                           parent, side_name(*side)));
    }
    if (s < last_side.back()) {
      throw ParseError(column, fmt::format("'{}' at column {}: branches must come in the order B, L, R", c, column));
    }
    if (tree.size() >= max_robots) {
      throw ParseError(column, fmt::format("sequence too long at column {}: more than {} robots", column, max_robots));
    }
    last_side.back() = s;
    open.push_back(tree.add_child(parent, *side));
    last_side.push_back(-1);
  }
  if (open.size() > 1) {
    throw ParseError(text.size() + 1,
                     fmt::format("unbalanced sequence: {} branch{} still open at the end (column {}); expected '0'",
                                 open.size() - 1, open.size() == 2 ? "" : "es", text.size() + 1));
  }
  return tree;
}

Branches branches(std::string_view sequence) {
  Branches out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const char c = sequence[i];
    if (c == '0') {
      if (--depth == 0) {
        const auto side = side_of_symbol(sequence[start]);
        if (side) out[static_cast<int>(*side)] = std::string(sequence.substr(start, i - start + 1));
      }
    } else {
      if (depth++ == 0) start = i;
    }
  }
  return out;
}

std::string handover_sequence(std::string_view branch) {
  if (branch.size() < 2) return {};
  return std::string(branch.substr(1, branch.size() - 2));
}

}  // namespace morphcheck::organisms
