// The liveness engine against a brute force on small random systems (up to
// 7 states, self-loops included): the verdicts must agree, and every lasso
// must be a real cycle, off the goal, fair under the fairness asked for.
//
// The brute force: a run that never finishes either stops in a state
// without steps, or from some point on visits exactly a set S of states
// (before the goal) infinitely often. The best such run takes every edge
// inside S infinitely often (doing more only serves more classes), which it
// can iff S is strongly connected with an edge inside it (a single state
// counts only with a self-loop). So an unfinished fair run exists iff some
// reachable dead end or some such S is fair: weak, every class enabled in
// every state of S is taken inside S; strong, every class enabled in some
// state of S is. Fault steps (class kFaultClass) are in no class: never owed,
// and taking one serves nothing. 2^7 subsets: exact and cheap.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "morphcheck/checker/liveness.hpp"
#include "toy_system.hpp"

namespace morphcheck::checker {
namespace {

using testing::ToyEdge;
using testing::ToySystem;

struct Random {
  int states;
  std::vector<ToyEdge> edges;
  std::set<std::uint64_t> goals;
};

Random make_random(std::mt19937& rng) {
  Random r;
  r.states = std::uniform_int_distribution<int>(1, 7)(rng);
  const int classes = std::uniform_int_distribution<int>(1, 4)(rng);
  std::uniform_int_distribution<int> state(0, r.states - 1);
  std::uniform_int_distribution<int> cls(1, classes);
  const int m = std::uniform_int_distribution<int>(0, 3 * r.states)(rng);
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;  // no parallel edges with one label
  for (int i = 0; i < m; ++i) {
    const auto from = static_cast<std::uint64_t>(state(rng));
    // Self-loops on purpose, often: they are the cases that went wrong.
    const auto to = std::bernoulli_distribution(0.25)(rng) ? from : static_cast<std::uint64_t>(state(rng));
    // About one step in six a fault, which no fairness constraint covers.
    const std::uint64_t c = std::bernoulli_distribution(1.0 / 6)(rng) ? testing::kFaultClass : static_cast<std::uint64_t>(cls(rng));
    const std::uint64_t label = c * 100 + static_cast<std::uint64_t>(i % 50);
    if (seen.insert({from, label}).second) r.edges.push_back({from, to, label});
  }
  for (int v = 1; v < r.states; ++v) {
    if (std::bernoulli_distribution(0.2)(rng)) r.goals.insert(static_cast<std::uint64_t>(v));
  }
  // Goal states are where runs end: no steps out of them (as in the model).
  std::erase_if(r.edges, [&](const ToyEdge& e) { return r.goals.count(e.from) != 0; });
  return r;
}

/// The classes fairness may owe in v: those of its steps, faults left out.
std::vector<std::uint64_t> classes_of(const Random& r, std::uint64_t v) {
  std::vector<std::uint64_t> out;
  for (const ToyEdge& e : r.edges) if (e.from == v && e.label / 100 != testing::kFaultClass) out.push_back(e.label / 100);
  return out;
}

bool has_steps(const Random& r, std::uint64_t v) {
  return std::any_of(r.edges.begin(), r.edges.end(), [&](const ToyEdge& e) { return e.from == v; });
}

/// States reachable from 0 without passing a goal state (goals excluded).
std::vector<bool> before_goal(const Random& r) {
  std::vector<bool> live(static_cast<std::size_t>(r.states), false);
  if (r.goals.count(0)) return live;
  live[0] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const ToyEdge& e : r.edges) {
      if (live[e.from] && !live[e.to] && !r.goals.count(e.to)) live[e.to] = grew = true;
    }
  }
  return live;
}

bool strongly_connected_with_edge(const Random& r, unsigned set) {
  auto in = [&](std::uint64_t v) { return (set >> v) & 1u; };
  bool edge = false;
  for (const ToyEdge& e : r.edges) edge = edge || (in(e.from) && in(e.to));
  if (!edge) return false;
  const int first = std::countr_zero(set);
  auto reach = [&](bool forward) {
    unsigned seen = 1u << first;
    for (bool grew = true; grew;) {
      grew = false;
      for (const ToyEdge& e : r.edges) {
        if (!in(e.from) || !in(e.to)) continue;
        const auto a = forward ? e.from : e.to, b = forward ? e.to : e.from;
        if (((seen >> a) & 1u) && !((seen >> b) & 1u)) { seen |= 1u << b; grew = true; }
      }
    }
    return seen == set;
  };
  return reach(true) && reach(false);
}

bool fair_set(const Random& r, unsigned set, Fairness f) {
  if (f == Fairness::None) return true;
  std::set<std::uint64_t> taken;
  for (const ToyEdge& e : r.edges) if (((set >> e.from) & 1u) && ((set >> e.to) & 1u)) taken.insert(e.label / 100);
  std::set<std::uint64_t> owed;  // weak: enabled in every state; strong: in some state
  bool first = true;
  for (int v = 0; v < r.states; ++v) {
    if (!((set >> v) & 1u)) continue;
    const auto c = classes_of(r, static_cast<std::uint64_t>(v));
    const std::set<std::uint64_t> here(c.begin(), c.end());
    if (f == Fairness::Strong || first) {
      owed.insert(here.begin(), here.end());
    } else {
      std::erase_if(owed, [&](std::uint64_t k) { return here.count(k) == 0; });
    }
    first = false;
  }
  for (std::uint64_t k : owed) if (!taken.count(k)) return false;
  return true;
}

bool brute_unfinished_fair_run(const Random& r, Fairness f) {
  const auto live = before_goal(r);
  for (int v = 0; v < r.states; ++v) {
    if (live[static_cast<std::size_t>(v)] && !has_steps(r, static_cast<std::uint64_t>(v))) return true;
  }
  for (unsigned set = 1; set < (1u << r.states); ++set) {
    bool inside = true;
    for (int v = 0; v < r.states; ++v) inside = inside && (!((set >> v) & 1u) || live[static_cast<std::size_t>(v)]);
    if (inside && strongly_connected_with_edge(r, set) && fair_set(r, set, f)) return true;
  }
  return false;
}

/// The lasso's cycle repeated for ever is fair: the same test as fair_set,
/// on the states and steps of the cycle.
bool cycle_is_fair(const Random& r, const Counterexample& cx, Fairness f) {
  if (f == Fairness::None) return true;
  std::set<std::uint64_t> taken, owed;
  for (std::size_t i = *cx.loop_start; i < cx.labels.size(); ++i) taken.insert(cx.labels[i] / 100);
  bool first = true;
  for (std::size_t i = *cx.loop_start; i < cx.labels.size(); ++i) {
    const auto c = classes_of(r, cx.states[i][0]);
    const std::set<std::uint64_t> here(c.begin(), c.end());
    if (f == Fairness::Strong || first) {
      owed.insert(here.begin(), here.end());
    } else {
      std::erase_if(owed, [&](std::uint64_t k) { return here.count(k) == 0; });
    }
    first = false;
  }
  for (std::uint64_t k : owed) if (!taken.count(k)) return false;
  return true;
}

TEST(LivenessRandom, AgreesWithBruteForceAndEveryLassoIsARealFairCycle) {
  std::mt19937 rng(20261213);
  int lassos = 0, self_loop_lassos = 0, dead_ends = 0;
  for (int round = 0; round < 3000; ++round) {
    const Random r = make_random(rng);
    const ToySystem sys(r.edges, r.goals);
    for (Fairness f : {Fairness::None, Fairness::Weak, Fairness::Strong}) {
      LivenessDef what;
      what.fairness = f;
      what.metrics = false;
      const LivenessResult res = check_liveness(sys, CheckDef{}, what);
      ASSERT_TRUE(res.exhausted);
      const LivenessOutcome& o = res.outcomes.at(1);
      const bool expect = brute_unfinished_fair_run(r, f);
      ASSERT_EQ(o.verdict == Verdict::Violated, expect) << "round " << round << ", fairness " << to_string(f);
      if (!expect) continue;
      ASSERT_TRUE(o.trace);
      const Counterexample& cx = *o.trace;
      ASSERT_EQ(cx.states.size(), cx.labels.size() + 1);
      ASSERT_EQ(cx.states.front()[0], 0u);
      for (std::size_t i = 0; i < cx.labels.size(); ++i) {
        ASSERT_TRUE(sys.has_step(cx.states[i][0], cx.labels[i], cx.states[i + 1][0])) << "round " << round << " step " << i;
      }
      for (const auto& s : cx.states) ASSERT_FALSE(r.goals.count(s[0])) << "round " << round;
      if (cx.loop_start) {
        ++lassos;
        ASSERT_LT(*cx.loop_start, cx.labels.size()) << "round " << round << ": a cycle has a step";
        ASSERT_EQ(cx.states.back(), cx.states[*cx.loop_start]) << "round " << round;
        ASSERT_TRUE(cycle_is_fair(r, cx, f)) << "round " << round << ", fairness " << to_string(f);
        if (cx.labels.size() - *cx.loop_start == 1) ++self_loop_lassos;
      } else {
        ++dead_ends;
        ASSERT_FALSE(has_steps(r, cx.states.back()[0]))
            << "round " << round << ": a finite run must end in a state without steps";
      }
    }
  }
  // The generator reaches every kind of answer (pinned: a change of the
  // generator or the seed shows here).
  EXPECT_GT(lassos, 1000);
  EXPECT_GT(self_loop_lassos, 100);
  EXPECT_GT(dead_ends, 500);
}

}  // namespace
}  // namespace morphcheck::checker
