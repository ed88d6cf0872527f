// Hand-worked geometric cases (docs/shapes.md, "The pre-analysis"), and the
// pre-analysis checked against brute force over every docking order.

#include <gtest/gtest.h>

#include <functional>

#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::organisms {
namespace {

ShapeAnalysis analyse(const char* sequence, bool socket = true) {
  AnalysisOptions options;
  options.grid.socket = socket;
  return analyse_shape(parse_sequence(sequence), options);
}

TEST(Grid, PlacementsFollowTheHeadingRules) {
  // Organism 2: the seed faces north; its back child continues south facing
  // north; its left child sits west facing east; its right child east facing west.
  const Layout layout(parse_sequence("BBBLB00RB00000LB00RB00"));
  EXPECT_EQ(layout.placement(0).cell, (Cell{0, 0}));
  EXPECT_EQ(layout.placement(1).cell, (Cell{0, -1}));
  EXPECT_EQ(layout.placement(1).heading, (Heading{0, 1}));
  EXPECT_EQ(layout.placement(8).cell, (Cell{-1, 0}));
  EXPECT_EQ(layout.placement(8).heading, (Heading{1, 0}));
  EXPECT_EQ(layout.placement(10).cell, (Cell{1, 0}));
  EXPECT_EQ(layout.placement(10).heading, (Heading{-1, 0}));
  // Robot "10" (id 4) is the left child of robot "7" (id 3, at (0,-3) facing north).
  EXPECT_EQ(layout.placement(4).cell, (Cell{-1, -3}));
  EXPECT_TRUE(layout.embeddable());
  // The site where id 4 docks: its cell, and the approach two steps out.
  const SiteGeometry site = layout.site_of(4);
  EXPECT_EQ(site.cell, (Cell{-1, -3}));
  EXPECT_EQ(site.approach, (Cell{-2, -3}));
}

TEST(Geometry, ShapeThatRunsIntoTheSocket) {
  // Left, then its left (north-west), then its left again: (0,1), the socket.
  const ShapeAnalysis a = analyse("LLL000");
  EXPECT_FALSE(a.embeddable);
  ASSERT_TRUE(a.collision.has_value());
  EXPECT_EQ(a.collision->robot, 3);
  EXPECT_FALSE(a.collision->other.has_value());
  EXPECT_EQ(a.collision->cell, kSocketCell);
  EXPECT_FALSE(a.single_entry_open);
  EXPECT_FALSE(a.multiple_entries_open);
  EXPECT_EQ(a.some_order_open, false);
  EXPECT_EQ(describe(*a.collision, parse_sequence("LLL000")), "robot 3 lands on the power socket at (0,1)");
  // Without the socket the same shape fits.
  EXPECT_TRUE(analyse("LLL000", false).embeddable);
}

TEST(Geometry, TwoRobotsOnOneCell) {
  const ShapeAnalysis a = analyse("LLLL0000", false);
  EXPECT_FALSE(a.embeddable);
  ASSERT_TRUE(a.collision && a.collision->other);
  EXPECT_EQ(*a.collision->other, 0);
  EXPECT_EQ(a.collision->robot, 4);
  EXPECT_EQ(describe(*a.collision, parse_sequence("LLLL0000")), "robots 0 and 4 both need cell (0,0)");
}

TEST(Geometry, ApproachCellIsTheSocket) {
  // RBRR0000: robot 4 docks on robot 3's right face at (1,1) and would have
  // to drive in from (0,1), where the socket is. No order can avoid it.
  const ShapeAnalysis a = analyse("RBRR0000");
  EXPECT_TRUE(a.embeddable);
  EXPECT_FALSE(a.single_entry_open);
  EXPECT_FALSE(a.multiple_entries_open);
  EXPECT_EQ(a.some_order_open, false);
  ASSERT_TRUE(a.single_entry_closure.has_value());
  const SiteClosure& c = *a.single_entry_closure;
  EXPECT_EQ(c.child, 4);
  EXPECT_EQ(c.recruiter, 3);
  EXPECT_EQ(c.side, Side::Right);
  EXPECT_EQ(c.site.cell, (Cell{1, 1}));
  EXPECT_EQ(c.site.approach, kSocketCell);
  EXPECT_EQ(c.cause, ClosureCause::ApproachIsSocket);
  EXPECT_TRUE(c.socket_blocks);
  EXPECT_TRUE(c.blockers.empty());
  EXPECT_EQ(describe(c, parse_sequence("RBRR0000")),
            "robot 4 cannot dock at the right face of robot 3: its approach cell (0,1) is the power socket "
            "(docked: 0 1 2 3)");
  // Without the socket nothing is in the way.
  const ShapeAnalysis free = analyse("RBRR0000", false);
  EXPECT_TRUE(free.single_entry_open && free.multiple_entries_open && free.some_order_open == true);
}

TEST(Geometry, ApproachTakenInSingleEntryButAnotherOrderWorks) {
  // Robot 5's approach cell (-1,-2) is robot 3's cell; robot 3 comes first
  // in pre-order, but docking robot 5 before it finishes the shape.
  const ShapeAnalysis a = analyse("BBL000LR00");
  EXPECT_TRUE(a.embeddable);
  EXPECT_FALSE(a.single_entry_open);
  EXPECT_FALSE(a.multiple_entries_open);
  EXPECT_EQ(a.some_order_open, true);
  ASSERT_TRUE(a.single_entry_closure.has_value());
  EXPECT_EQ(a.single_entry_closure->cause, ClosureCause::ApproachTaken);
  EXPECT_EQ(a.single_entry_closure->blockers, std::vector<NodeId>{3});
  EXPECT_EQ(a.single_entry_closure->docked, (std::vector<NodeId>{0, 1, 2, 3, 4}));
  // The smallest closing set for multiple entries: robot 3 and its parents,
  // and robot 5's parent.
  ASSERT_TRUE(a.multiple_entries_closure.has_value());
  EXPECT_EQ(a.multiple_entries_closure->child, 5);
  EXPECT_EQ(a.multiple_entries_closure->docked, (std::vector<NodeId>{0, 1, 2, 3, 4}));
}

TEST(Geometry, WallsInAFreeCell) {
  // The seed's back site (0,-1) is approached from (0,-2). The left arm
  // curls round to (-1,-2), (-1,-3), (0,-3) and the right arm reaches
  // (1,-2): once both are in, (0,-2) is a pocket closed on three sides and
  // the site cell is the fourth. Pre-order docks robot 1 first, so single
  // entry works; multiple entries may wall it in.
  const char* sequence = "B0LRBBR00000RLB000";
  const ShapeAnalysis a = analyse(sequence);
  EXPECT_TRUE(a.embeddable);
  EXPECT_TRUE(a.single_entry_open);
  EXPECT_FALSE(a.multiple_entries_open);
  EXPECT_EQ(a.some_order_open, true);
  EXPECT_FALSE(a.single_entry_closure.has_value());
  ASSERT_TRUE(a.multiple_entries_closure.has_value());
  const SiteClosure& c = *a.multiple_entries_closure;
  EXPECT_EQ(c.child, 1);
  EXPECT_EQ(c.cause, ClosureCause::WalledIn);
  EXPECT_EQ(c.site.approach, (Cell{0, -2}));
  EXPECT_EQ(c.blockers, (std::vector<NodeId>{4, 6, 9}));
  EXPECT_FALSE(c.socket_blocks);
  EXPECT_EQ(c.docked, (std::vector<NodeId>{0, 2, 3, 4, 5, 6, 7, 8, 9}));

  // The pocket itself, straight from the grid.
  const Tree tree = parse_sequence(sequence);
  const Layout layout(tree);
  Occupancy occ = Occupancy::for_layout(layout);
  for (NodeId id : c.docked) occ.occupy(layout.placement(id).cell);
  EXPECT_FALSE(occ.site_open(layout.site_of(1)));
  EXPECT_EQ(occ.enclosure(layout.site_of(1)), std::vector<Cell>{(Cell{0, -2})});
}

TEST(Geometry, LibraryFreeShapesAreOpenEverywhere) {
  for (const char* s : {"", "B0", "B0L0R0", "BB00", "BBBB0000"}) {
    const ShapeAnalysis a = analyse(s);
    EXPECT_TRUE(a.embeddable && a.single_entry_open && a.multiple_entries_open && a.some_order_open == true) << s;
  }
}

// Brute force: try every parent-first order, site by site on a fresh grid.
struct Oracle {
  bool embeddable = false;
  bool pre_order = false;
  bool every_order = true;
  bool some_order = false;
};

Oracle brute_force(const Tree& tree) {
  Oracle out;
  const Layout layout(tree);
  out.embeddable = layout.embeddable();
  if (!out.embeddable) return {false, false, false, false};
  std::vector<bool> docked(tree.size(), false);
  std::vector<NodeId> order;
  std::function<void(Occupancy&)> walk = [&](Occupancy& occ) {
    if (order.size() == tree.size()) {
      out.some_order = true;
      bool pre = true;
      for (std::size_t i = 0; i < order.size(); ++i) pre = pre && order[i] == i;
      out.pre_order = out.pre_order || pre;
      return;
    }
    for (NodeId id = 1; id < tree.size(); ++id) {
      if (docked[id] || !docked[tree.node(id).parent]) continue;
      if (!occ.site_open(layout.site_of(id))) {
        out.every_order = false;
        continue;
      }
      Occupancy grown = occ;
      grown.occupy(layout.placement(id).cell);
      docked[id] = true;
      order.push_back(id);
      walk(grown);
      order.pop_back();
      docked[id] = false;
    }
  };
  Occupancy occ = Occupancy::for_layout(layout);
  occ.occupy(layout.placement(0).cell);
  docked[0] = true;
  order.push_back(0);
  walk(occ);
  return out;
}

TEST(Geometry, AgreesWithBruteForceOverEveryOrderUpToSixRobots) {
  for (std::size_t n = 1; n <= 6; ++n) {
    for_each_tree(n, [&](const Tree& tree, std::string_view sequence) {
      const Oracle o = brute_force(tree);
      const ShapeAnalysis a = analyse_shape(tree);
      EXPECT_EQ(a.embeddable, o.embeddable) << sequence;
      EXPECT_EQ(a.single_entry_open, o.pre_order) << sequence;
      EXPECT_EQ(a.multiple_entries_open, o.embeddable && o.every_order) << sequence;
      EXPECT_EQ(a.some_order_open, o.some_order) << sequence;
      // The verdicts nest: every order => pre-order => some order.
      if (a.multiple_entries_open) {
        EXPECT_TRUE(a.single_entry_open) << sequence;
      }
      if (a.single_entry_open) {
        EXPECT_EQ(a.some_order_open, true) << sequence;
      }
      return true;
    });
  }
}

TEST(Geometry, SweepCountsAreStable) {
  // Golden numbers: a change here is a change of the open-site rule.
  struct Row { std::size_t n; int embeddable, single, multiple, some; };
  const Row rows[] = {{4, 53, 53, 53, 53}, {5, 245, 243, 243, 243}, {6, 1164, 1137, 1130, 1144},
                      {7, 5628, 5382, 5298, 5466}};
  AnalysisOptions options;
  options.explain = false;
  for (const Row& r : rows) {
    int embeddable = 0, single = 0, multiple = 0, some = 0;
    for_each_tree(r.n, [&](const Tree& tree, std::string_view) {
      const ShapeAnalysis a = analyse_shape(tree, options);
      embeddable += a.embeddable;
      single += a.single_entry_open;
      multiple += a.multiple_entries_open;
      some += a.some_order_open.value_or(false);
      return true;
    });
    EXPECT_EQ(embeddable, r.embeddable) << r.n;
    EXPECT_EQ(single, r.single) << r.n;
    EXPECT_EQ(multiple, r.multiple) << r.n;
    EXPECT_EQ(some, r.some) << r.n;
  }
}

TEST(Geometry, SearchBoundGivesUndecidedNotAGuess) {
  AnalysisOptions options;
  options.max_downsets = 1;
  const ShapeAnalysis a = analyse_shape(parse_sequence("BBL000LR00"), options);
  EXPECT_FALSE(a.single_entry_open);
  EXPECT_FALSE(a.some_order_open.has_value());
}

}  // namespace
}  // namespace morphcheck::organisms
