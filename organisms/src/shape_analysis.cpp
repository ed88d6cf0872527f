#include "morphcheck/organisms/shape_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <unordered_set>

#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::organisms {

namespace {

using Mask = std::uint32_t;
static_assert(kMaxRobots <= 32, "docked sets are 32-bit masks");

Mask bit(NodeId id) { return Mask{1} << id; }

// Everything the checks need about one tree, computed once.
class Context {
 public:
  Context(const Tree& tree, const Layout& layout)
      : tree_(tree), layout_(layout), empty_(Occupancy::for_layout(layout)), n_(tree.size()) {
    all_ = n_ == 32 ? ~Mask{0} : (bit(static_cast<NodeId>(n_)) - 1);
    subtree_.assign(n_, 0);
    // Children have larger pre-order ids, so a reverse sweep sees every
    // subtree complete before its parent.
    for (std::size_t i = n_; i-- > 0;) {
      const auto id = static_cast<NodeId>(i);
      subtree_[i] |= bit(id);
      const NodeId p = tree.node(id).parent;
      if (p != kNoNode) subtree_[p] |= subtree_[i];
    }
  }

  std::size_t size() const { return n_; }
  Mask all() const { return all_; }
  Mask subtree(NodeId id) const { return subtree_[id]; }
  NodeId parent(NodeId id) const { return tree_.node(id).parent; }
  SiteGeometry site(NodeId id) const { return layout_.site_of(id); }
  Cell cell(NodeId id) const { return layout_.placement(id).cell; }
  bool socket() const { return layout_.options().socket; }

  Occupancy occupancy(Mask docked) const {
    Occupancy occ = empty_;
    for (std::size_t i = 0; i < n_; ++i) {
      if (docked & bit(static_cast<NodeId>(i))) occ.occupy(cell(static_cast<NodeId>(i)));
    }
    return occ;
  }

  std::vector<NodeId> members(Mask docked) const {
    std::vector<NodeId> out;
    for (std::size_t i = 0; i < n_; ++i) {
      if (docked & bit(static_cast<NodeId>(i))) out.push_back(static_cast<NodeId>(i));
    }
    return out;
  }

  // Names what closed `child`'s site, given the robots docked at that moment.
  SiteClosure closure(NodeId child, Mask docked) const {
    const Occupancy occ = occupancy(docked);
    SiteClosure out;
    out.child = child;
    out.recruiter = parent(child);
    out.side = tree_.node(child).side_in_parent;
    out.site = site(child);
    out.docked = members(docked);
    const Cell a = out.site.approach;
    if (socket() && a == kSocketCell) {
      out.cause = ClosureCause::ApproachIsSocket;
      out.socket_blocks = true;
      return out;
    }
    for (NodeId id : out.docked) {
      if (cell(id) == a) {
        out.cause = ClosureCause::ApproachTaken;
        out.blockers.push_back(id);
        return out;
      }
    }
    out.cause = ClosureCause::WalledIn;
    const std::vector<Cell> region = occ.enclosure(out.site);
    auto borders = [&](Cell c) {
      return std::any_of(region.begin(), region.end(), [&](Cell r) {
        const Cell d = r - c;
        return std::abs(d.x) + std::abs(d.y) == 1;
      });
    };
    for (NodeId id : out.docked) {
      if (borders(cell(id))) out.blockers.push_back(id);
    }
    out.socket_blocks = socket() && borders(kSocketCell);
    return out;
  }

 private:
  const Tree& tree_;
  const Layout& layout_;
  Occupancy empty_;                   // the grid with only the socket (if any)
  std::size_t n_;
  Mask all_ = 0;
  std::vector<Mask> subtree_;         // per node: its subtree's robots
};

// (a): robots dock in pre-order, which is sortedNodeList order.
std::optional<NodeId> single_entry_failure(const Context& ctx) {
  Occupancy occ = ctx.occupancy(bit(0));
  for (std::size_t i = 1; i < ctx.size(); ++i) {
    const auto id = static_cast<NodeId>(i);
    if (!occ.site_open(ctx.site(id))) return id;
    occ.occupy(ctx.cell(id));
  }
  return std::nullopt;
}

// The shortest prefix of the single-entry order that already closes the site.
SiteClosure explain_single_entry(const Context& ctx, NodeId child) {
  Mask docked = 0;
  for (NodeId k = 0; k < child; ++k) {
    docked |= bit(k);
    if (k < ctx.parent(child)) continue;  // the recruiter must be there
    if (!ctx.occupancy(docked).site_open(ctx.site(child))) break;
  }
  return ctx.closure(child, docked);
}

// (b): sites only close as robots arrive, so robot v's site is at its worst
// when every robot outside v's subtree has docked.
std::optional<NodeId> multiple_entries_failure(const Context& ctx) {
  for (std::size_t i = 1; i < ctx.size(); ++i) {
    const auto id = static_cast<NodeId>(i);
    if (!ctx.occupancy(ctx.all() & ~ctx.subtree(id)).site_open(ctx.site(id))) return id;
  }
  return std::nullopt;
}

// A smallest parent-closed set of docked robots in which some robot about to
// dock finds its site closed: breadth first over sets by size. Falls back to
// the worst-case set of `fallback` when the search grows past the bound.
SiteClosure explain_multiple_entries(const Context& ctx, NodeId fallback, std::size_t max_sets) {
  std::vector<Mask> layer{bit(0)};
  std::unordered_set<Mask> seen{bit(0)};
  while (!layer.empty() && seen.size() <= max_sets) {
    std::vector<Mask> next;
    for (Mask docked : layer) {
      const Occupancy occ = ctx.occupancy(docked);
      for (std::size_t i = 1; i < ctx.size(); ++i) {
        const auto id = static_cast<NodeId>(i);
        if ((docked & bit(id)) || !(docked & bit(ctx.parent(id)))) continue;
        if (!occ.site_open(ctx.site(id))) return ctx.closure(id, docked);
        if (seen.insert(docked | bit(id)).second) next.push_back(docked | bit(id));
      }
    }
    layer = std::move(next);
  }
  return ctx.closure(fallback, ctx.all() & ~ctx.subtree(fallback));
}

// (c): depth-first search for one parent-first order that finishes.
class OrderSearch {
 public:
  OrderSearch(const Context& ctx, std::size_t max_sets) : ctx_(ctx), max_sets_(max_sets) {}

  std::optional<bool> run() {
    const bool found = completes(bit(0), ctx_.occupancy(bit(0)));
    if (found) return true;
    if (exhausted_) return std::nullopt;
    return false;
  }
  std::size_t explored() const { return explored_; }

 private:
  bool completes(Mask docked, const Occupancy& occ) {
    if (docked == ctx_.all()) return true;
    if (dead_.count(docked) || exhausted_) return false;
    if (++explored_ > max_sets_) {
      exhausted_ = true;
      return false;
    }
    // A robot still to come whose site is already closed can never dock.
    for (std::size_t i = 1; i < ctx_.size(); ++i) {
      const auto id = static_cast<NodeId>(i);
      if (!(docked & bit(id)) && !occ.site_open(ctx_.site(id))) {
        dead_.insert(docked);
        return false;
      }
    }
    for (std::size_t i = 1; i < ctx_.size(); ++i) {
      const auto id = static_cast<NodeId>(i);
      if ((docked & bit(id)) || !(docked & bit(ctx_.parent(id)))) continue;
      Occupancy grown = occ;
      grown.occupy(ctx_.cell(id));
      if (completes(docked | bit(id), grown)) return true;
    }
    dead_.insert(docked);
    return false;
  }

  const Context& ctx_;
  std::size_t max_sets_;
  std::unordered_set<Mask> dead_;     // sets from which no order finishes
  std::size_t explored_ = 0;
  bool exhausted_ = false;
};

Collision find_collision(const Layout& layout) {
  Collision c;
  c.robot = *layout.first_collision();
  c.cell = layout.placement(c.robot).cell;
  for (NodeId id = 0; id < c.robot; ++id) {
    if (layout.placement(id).cell == c.cell) {
      c.other = id;
      break;
    }
  }
  return c;
}

std::string name_list(const std::vector<NodeId>& ids, const Tree& tree) {
  std::string out;
  for (NodeId id : ids) {
    if (!out.empty()) out += ' ';
    out += tree.display_name(id);
  }
  return out;
}

}  // namespace

ShapeAnalysis analyse_shape(const Tree& tree, const AnalysisOptions& options) {
  ShapeAnalysis out;
  const Layout layout(tree, options.grid);
  out.embeddable = layout.embeddable();
  if (!out.embeddable) {
    out.collision = find_collision(layout);
    return out;
  }
  const Context ctx(tree, layout);
  const std::optional<NodeId> single = single_entry_failure(ctx);
  out.single_entry_open = !single;
  // (b) implies (a): pre-order is one of the parent-first orders.
  const std::optional<NodeId> multiple = single ? single : multiple_entries_failure(ctx);
  out.multiple_entries_open = !multiple;
  if (out.single_entry_open) {
    out.some_order_open = true;
  } else {
    OrderSearch search(ctx, options.max_downsets);
    out.some_order_open = search.run();
    out.downsets_explored = search.explored();
  }
  if (options.explain) {
    if (single) out.single_entry_closure = explain_single_entry(ctx, *single);
    if (multiple) out.multiple_entries_closure = explain_multiple_entries(ctx, *multiple, options.max_downsets);
  }
  return out;
}

std::string_view cause_name(ClosureCause cause) {
  switch (cause) {
    case ClosureCause::ApproachTaken: return "approach-taken";
    case ClosureCause::ApproachIsSocket: return "approach-is-socket";
    case ClosureCause::WalledIn: return "walled-in";
  }
  return "?";
}

std::string describe(const SiteClosure& c, const Tree& tree) {
  const std::string where = fmt::format("robot {} cannot dock at the {} face of robot {}: its approach cell ({},{})",
                                        tree.display_name(c.child), side_name(c.side),
                                        tree.display_name(c.recruiter), c.site.approach.x, c.site.approach.y);
  std::string why;
  switch (c.cause) {
    case ClosureCause::ApproachIsSocket: why = "is the power socket"; break;
    case ClosureCause::ApproachTaken: why = fmt::format("is taken by robot {}", name_list(c.blockers, tree)); break;
    case ClosureCause::WalledIn: {
      std::string walls = c.blockers.empty() ? "" : fmt::format("robot{} {}", c.blockers.size() == 1 ? "" : "s",
                                                                name_list(c.blockers, tree));
      if (c.socket_blocks) walls += walls.empty() ? "the socket" : " and the socket";
      why = fmt::format("is walled in by {}", walls);
      break;
    }
  }
  return fmt::format("{} {} (docked: {})", where, why, name_list(c.docked, tree));
}

std::string describe(const Collision& c, const Tree& tree) {
  if (c.other) {
    return fmt::format("robots {} and {} both need cell ({},{})", tree.display_name(*c.other),
                       tree.display_name(c.robot), c.cell.x, c.cell.y);
  }
  return fmt::format("robot {} lands on the power socket at ({},{})", tree.display_name(c.robot), c.cell.x, c.cell.y);
}

}  // namespace morphcheck::organisms
