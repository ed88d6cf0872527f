// The mirror symmetry reduction (docs/checker.md, "Mirror symmetry
// reduction"). On every self-mirror shape of 3 to 5 robots (4 under the
// heavier configurations) that multiple entries can grow, under both
// variants, both worlds and each fault:
// - the mirror map is an automorphism of the reachable transition system:
//   g(initial) = initial, and for one in 4 reachable states s (a fixed
//   hash; one in 16 on organism 2) g(g(s)) = s and the
//   successors of g(s), with the properties each step violates, are the
//   images of the successors of s (as multisets), and s and g(s) violate the
//   same state properties, are equally final and equally goals;
// - Burnside: the quotient search stores exactly (|S| + |Fix|) / 2 states,
//   |S| the full search's count and |Fix| the reachable states g fixes;
// - reduced and full searches give the same verdicts and the same
//   counterexample lengths, and every lifted counterexample is a run of the
//   full model (verify_trace replays it).
// Instances without the symmetry are refused by mirror_symmetry, with the
// reason: a shape that is not its own mirror image, single entry, the
// wrong-branch mutant.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symmetry.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/mirror_map.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/mirror.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "morphcheck/properties/property.hpp"
#include "trace_check.hpp"

namespace morphcheck::testing {
namespace {

using checker::PropertyMask;
using checker::Verdict;
using properties::PropertyId;
using State = std::vector<std::uint64_t>;

struct Spec {
  std::string shape;
  model::Strategy strategy = model::Strategy::MultipleEntries;
  model::Variant variant = model::Variant::Paper;
  model::Mutation mutation = model::Mutation::None;
  int k = 1;
  std::string faults = "none";
  model::WorldKind world = model::WorldKind::Exclusive;
};

std::string describe(const Spec& s) {
  return s.shape + (s.strategy == model::Strategy::SingleEntry ? " single " : " multiple ") +
         std::string(model::to_string(s.variant)) + " K=" + std::to_string(s.k) + " faults=" + s.faults +
         (s.world == model::WorldKind::Exclusive ? " exclusive" : " permissive") +
         (s.mutation == model::Mutation::None ? "" : " mutant " + std::string(model::to_string(s.mutation)));
}

std::unique_ptr<model::AbstractModel> make_model(const Spec& s) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(s.shape).tree;
  inst.protocol = {s.strategy, s.variant, s.mutation};
  inst.free_robots = s.k;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(s.faults));
  inst.world = s.world;
  return std::make_unique<model::AbstractModel>(std::move(inst));
}

struct Successor {
  State state;
  PropertyMask step_violations;
  friend auto operator<=>(const Successor&, const Successor&) = default;
};

struct Collect final : checker::SuccessorVisitor {
  int words;
  std::vector<Successor> out;
  explicit Collect(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t, PropertyMask v) override {
    out.push_back({State(s, s + words), v});
  }
};

State image(const checker::StateSymmetry& g, const State& s) {
  State out(s.size());
  g.apply(s.data(), out.data());
  return out;
}

/// Explores every reachable state and checks the automorphism conditions on
/// one in `sample` of them (chosen by a fixed hash of the state, so the
/// choice is the same on every run); returns the reachable states.
std::set<State> explore_and_check_commutation(const checker::ProtocolSystem& system, const checker::StateSymmetry& g,
                                              std::uint64_t sample) {
  const int w = system.words();
  State init(static_cast<std::size_t>(w));
  system.initial_state(init.data());
  EXPECT_EQ(image(g, init), init) << "the initial state is not fixed by the mirror";
  std::set<State> seen{init};
  std::vector<State> queue{init};
  auto ex = system.make_expander();
  int failures = 0;
  while (!queue.empty() && failures < 3) {
    const State s = queue.back();
    queue.pop_back();
    Collect a(w), b(w);
    const checker::Expansion ea = ex->expand(s.data(), a);
    for (const Successor& t : a.out) {
      if (seen.insert(t.state).second) queue.push_back(t.state);
    }
    if ((s[0] * 0x9E3779B97F4A7C15ull >> 40) % sample != 0) continue;
    const State gs = image(g, s);
    if (image(g, gs) != s) { ADD_FAILURE() << "the mirror is not an involution"; ++failures; }
    const checker::Expansion eb = ex->expand(gs.data(), b);
    if (ea.state_violations != eb.state_violations || ea.final != eb.final || system.is_goal(s.data()) != system.is_goal(gs.data())) {
      ADD_FAILURE() << "a state and its mirror image differ in their properties";
      ++failures;
    }
    std::vector<Successor> mapped;
    for (const Successor& t : a.out) mapped.push_back({image(g, t.state), t.step_violations});
    std::sort(mapped.begin(), mapped.end());
    std::sort(b.out.begin(), b.out.end());
    if (mapped != b.out) {
      ADD_FAILURE() << "succ(mirror(s)) != mirror(succ(s)): " << mapped.size() << " against " << b.out.size() << " successors";
      ++failures;
    }
  }
  return seen;
}

struct Counts {
  std::uint64_t full = 0;
  std::uint64_t fixed = 0;
  std::uint64_t reduced = 0;
  int lifted_off_quotient = 0;  // counterexamples whose run leaves the canonical states (the lift mirrored a step)
};

/// Full and reduced searches of one instance, compared; with `commutation`,
/// the automorphism is checked on a sample of the reachable states and Burnside's count
/// against the explored set.
Counts compare(const Spec& spec, bool commutation, std::uint64_t sample = 1) {
  SCOPED_TRACE(describe(spec));
  const auto model = make_model(spec);
  const checker::ProtocolSystem system(*model);
  std::string why;
  const auto g = checker::mirror_symmetry(*model, why);
  EXPECT_TRUE(g) << why;
  if (!g) return {};
  checker::CheckDef def;
  const checker::CheckResult full = checker::breadth_first_search(system, def);
  def.symmetry = g.get();
  def.threads = 2;  // the quotient search, like the full one, does not depend on the thread count
  const checker::CheckResult reduced = checker::breadth_first_search(system, def);
  EXPECT_EQ(full.exhausted, reduced.exhausted);
  Counts c{full.stats.states, 0, reduced.stats.states};
  if (commutation) {
    const std::set<State> all = explore_and_check_commutation(system, *g, sample);
    for (const State& s : all) c.fixed += image(*g, s) == s;
    if (full.exhausted) {
      EXPECT_EQ(all.size(), full.stats.states);
      // Burnside, for a group of order 2: orbits = (|S| + |Fix|) / 2.
      EXPECT_EQ(2 * reduced.stats.states, full.stats.states + c.fixed);
    }
  }
  EXPECT_EQ(full.outcomes.size(), reduced.outcomes.size());
  for (std::size_t i = 0; i < full.outcomes.size() && i < reduced.outcomes.size(); ++i) {
    const auto& a = full.outcomes[i];
    const auto& b = reduced.outcomes[i];
    SCOPED_TRACE(std::string(properties::info(static_cast<PropertyId>(a.property)).name));
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(a.depth, b.depth);
    EXPECT_EQ(a.trace.has_value(), b.trace.has_value());
    if (a.trace && b.trace) {
      EXPECT_EQ(a.trace->length(), b.trace->length());
      EXPECT_EQ(a.trace->ends_with_violating_step, b.trace->ends_with_violating_step);
    }
  }
  expect_traces_verify(system, reduced, spec.shape);
  // The quotient's own paths (its states canonical): the lifted run has the
  // same length and each of its states has the path's state as canonical form.
  checker::CheckDef plain;
  const auto quotient = checker::quotient_system(system, *g);
  const checker::CheckResult q = checker::breadth_first_search(*quotient, plain);
  for (std::size_t i = 0; i < q.outcomes.size() && i < reduced.outcomes.size(); ++i) {
    if (!q.outcomes[i].trace || !reduced.outcomes[i].trace) continue;
    const auto& path = *q.outcomes[i].trace;
    const auto& run = *reduced.outcomes[i].trace;
    EXPECT_EQ(path.length(), run.length());
    bool off = false;
    for (std::size_t k = 0; k < path.states.size() && k < run.states.size(); ++k) {
      State canon(run.states[k].size());
      checker::canonicalise(*g, system.words(), run.states[k].data(), canon.data());
      EXPECT_EQ(canon, path.states[k]);
      off = off || run.states[k] != path.states[k];
    }
    c.lifted_off_quotient += off;
  }
  return c;
}

/// Shapes of 3..max robots that multiple entries can grow, that are their
/// own mirror image and have a left or right branch.
std::vector<std::string> self_mirror_shapes(std::size_t max_robots) {
  std::vector<std::string> out;
  for (std::size_t n = 3; n <= max_robots; ++n) {
    organisms::for_each_tree(n, [&](const organisms::Tree& t, std::string_view seq) {
      if (organisms::mirror_image(t).sequence() != seq) return true;
      if (seq.find('L') == std::string_view::npos) return true;
      organisms::AnalysisOptions quick;
      quick.explain = false;
      const organisms::ShapeAnalysis a = organisms::analyse_shape(t, quick);
      if (a.embeddable && a.multiple_entries_open) out.emplace_back(seq);
      return true;
    });
  }
  return out;
}

TEST(SymmetryReduction, MirrorIsAnAutomorphismAndBurnsideCountsTheOrbits) {
  struct Config {
    model::Variant variant;
    model::WorldKind world;
    int k;
    const char* faults;
    std::size_t max_robots;
  };
  const Config configs[] = {
      {model::Variant::Paper, model::WorldKind::Exclusive, 2, "ir-loss", 4},
      {model::Variant::Paper, model::WorldKind::Permissive, 2, "ir-loss", 4},
      {model::Variant::Hardened, model::WorldKind::Exclusive, 2, "ir-loss,stall", 4},
      {model::Variant::Paper, model::WorldKind::Exclusive, 1, "ir-loss,crosstalk,dock-fail", 4},
      {model::Variant::Hardened, model::WorldKind::Exclusive, 1, "crosstalk,bus-loss", 5},
      {model::Variant::Paper, model::WorldKind::Exclusive, 1, "bus-loss,death", 5},
      {model::Variant::Hardened, model::WorldKind::Permissive, 1, "stall,death", 5},
  };
  ASSERT_GE(self_mirror_shapes(4).size(), 2u);
  int with_fixed_points = 0, proper = 0, lifted_off = 0;
  for (const Config& c : configs) {
    for (const std::string& shape : self_mirror_shapes(c.max_robots)) {
      const Counts n = compare({shape, model::Strategy::MultipleEntries, c.variant, model::Mutation::None, c.k, c.faults, c.world}, true, 4);
      with_fixed_points += n.fixed > 0;
      lifted_off += n.lifted_off_quotient;
      proper += n.fixed < n.full;
    }
  }
  // The test means something: states fixed by the mirror and states not.
  EXPECT_GT(with_fixed_points, 0);
  EXPECT_GT(proper, 0);
  EXPECT_GT(lifted_off, 0);  // some lifted counterexample really mirrors a step
}

TEST(SymmetryReduction, BurnsideGoldenCountsOfOrganism2) {
  // Golden: the full count, the mirror-fixed count, the quotient's count.
  const Counts a = compare({"organism2", model::Strategy::MultipleEntries, model::Variant::Paper, model::Mutation::None, 1, "ir-loss"}, true, 16);
  // 13,921, 221 and 7,071 without the stuck-docking give-up: a lost
  // MSG-DockingReady no longer ends the run, so the organism grows on.
  EXPECT_EQ(a.full, 249877u);
  EXPECT_EQ(a.fixed, 947u);
  EXPECT_EQ(a.reduced, 125412u);
  const Counts b = compare({"organism2", model::Strategy::MultipleEntries, model::Variant::Hardened, model::Mutation::None, 1, "none"}, true, 16);
  EXPECT_EQ(b.full, 6751u);
  EXPECT_EQ(b.fixed, 131u);
  EXPECT_EQ(b.reduced, 3441u);
}

TEST(SymmetryReduction, PlantedBugsAreFoundWithTheShortestCounterexample) {
  for (const model::Mutation m : {model::Mutation::BeaconStaysOn, model::Mutation::LockOnInRange}) {
    for (const std::string& shape : {std::string("organism2"), self_mirror_shapes(5).back()}) {
      compare({shape, model::Strategy::MultipleEntries, model::Variant::Paper, m, 1, "none"}, false);
    }
  }
  // Violations of the protocol itself: paper under IR loss (no-deadlock,
  // lock-on-sender), with counterexamples that leave the mirror axis.
  compare({"organism2", model::Strategy::MultipleEntries, model::Variant::Paper, model::Mutation::None, 1, "ir-loss"}, false);
}

TEST(SymmetryReduction, InstancesWithoutTheSymmetryAreRefusedWithTheReason) {
  auto reason = [](const Spec& s) {
    const auto model = make_model(s);
    std::string why;
    const auto g = checker::mirror_symmetry(*model, why);
    EXPECT_FALSE(g);
    return why;
  };
  EXPECT_EQ(reason({"organism1"}), "the shape " + organisms::resolve_shape("organism1").tree.sequence() + " is not its own mirror image");
  EXPECT_EQ(reason({"LB00R0"}), "the shape LB00R0 is not its own mirror image");
  EXPECT_EQ(reason({"BB00"}), "the shape has no left or right branch: its mirror map is the identity, nothing to reduce");
  EXPECT_EQ(reason({"organism2", model::Strategy::SingleEntry}),
            "single entry recruits in recruitmentNodeList's order, which takes left branches before right ones: "
            "the mirror image of a run is not a run");
  EXPECT_EQ(reason({"organism2", model::Strategy::MultipleEntries, model::Variant::Paper, model::Mutation::WrongBranch}),
            "the planted wrong-branch bug hands a child the next sibling's branch in the order back, left, right, "
            "which the mirror image reverses");
}

TEST(SymmetryReduction, TheMirrorMapSwapsOrganism2sArms) {
  const auto model = make_model({"organism2"});
  const model::MirrorMap map(*model);
  ASSERT_EQ(map.unsupported(), "");
  const organisms::Tree& tree = model->instance().target;
  int moved = 0;
  for (organisms::NodeId n = 0; n < tree.size(); ++n) {
    EXPECT_EQ(map.node(map.node(n)), n);
    EXPECT_EQ(tree.depth(map.node(n)), tree.depth(n));
    moved += map.node(n) != n;
  }
  EXPECT_EQ(moved, 8);  // robots 2 and 7 each have a left and a right arm of two robots
  for (int s = 0; s < static_cast<int>(model->sites().size()); ++s) EXPECT_EQ(map.site(map.site(s)), s);
}

}  // namespace
}  // namespace morphcheck::testing
