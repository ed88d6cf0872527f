// The liveness engine on the protocol model. The counts pinned here are
// those of today's abstract model; the lead engineer's rework of the model
// (bodies on the grid, worlds) may change them: update the numbers, not the
// verdicts, unless the model change is meant to change a verdict.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <set>

#include "model_steps.hpp"
#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "memory_budget.hpp"
#include "morphcheck/organisms/resolve.hpp"

namespace morphcheck::checker {
namespace {

struct Spec {
  std::string shape = "B0";
  model::Strategy strategy = model::Strategy::MultipleEntries;
  model::Variant variant = model::Variant::Paper;
  int free_robots = 1;
  std::string faults = "none";
  Fairness fairness = Fairness::Weak;
  bool jostling = true;
  model::WorldKind world = model::WorldKind::Exclusive;
  model::DockingGiveUp give_up = model::kDefaultDockingGiveUp;
};

struct LiveRun {
  std::unique_ptr<model::AbstractModel> model;
  std::unique_ptr<ProtocolSystem> system;
  LivenessResult result;
  const LivenessOutcome& outcome(std::string_view name) const {
    for (const auto& o : result.outcomes) if (o.property == name) return o;
    throw std::logic_error("no such outcome");
  }
};

LiveRun run(const Spec& s) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(s.shape).tree;
  inst.protocol.strategy = s.strategy;
  inst.protocol.variant = s.variant;
  inst.free_robots = s.free_robots;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(s.faults));  // as check builds it
  inst.jostling = s.jostling;
  inst.world = s.world;
  inst.docking_give_up = s.give_up;
  LiveRun r;
  r.model = std::make_unique<model::AbstractModel>(std::move(inst));
  r.system = std::make_unique<ProtocolSystem>(*r.model);
  LivenessDef what;
  what.fairness = s.fairness;
  r.result = check_liveness(*r.system, CheckDef{}, what);
  return r;
}

/// Each step of the trace is a transition the model generates from the
/// state before it; a lasso's last step returns to states[loop_start].
void expect_model_run(const ProtocolSystem& sys, const Counterexample& cx) {
  std::vector<std::uint64_t> init(static_cast<std::size_t>(sys.words()));
  sys.initial_state(init.data());
  ASSERT_EQ(cx.states.front(), init);
  test::expect_transitions(sys, cx);
  if (cx.loop_start) {
    EXPECT_EQ(cx.states.back(), cx.states[*cx.loop_start]);
  }
  for (const auto& s : cx.states) EXPECT_FALSE(sys.is_goal(s.data()));
}

/// A step's fairness class: the system's, or (to show what the rule was
/// before faults left the classes) the kind, site and actor of any step.
using ClassOf = std::function<std::uint32_t(std::uint64_t)>;

std::uint32_t class_counting_faults(std::uint64_t label) {
  const model::Label l = model::Label::unpack(label);
  return (static_cast<std::uint32_t>(l.kind) << 24) | (static_cast<std::uint32_t>(l.site) << 16) | l.actor;
}

/// The fairness classes of the steps enabled in a state (faults, in no class, left out).
std::set<std::uint32_t> enabled_classes(const ProtocolSystem& sys, const std::vector<std::uint64_t>& state, const ClassOf& of) {
  struct Classes final : SuccessorVisitor {
    const ClassOf& of;
    std::set<std::uint32_t> out;
    explicit Classes(const ClassOf& o) : of(o) {}
    void operator()(const std::uint64_t*, std::uint64_t label, PropertyMask) override {
      if (of(label) != TransitionSystem::kUnconstrained) out.insert(of(label));
    }
  } c(of);
  sys.make_expander()->expand(state.data(), c, 0);
  return c.out;
}

/// The classes the fairness owes on the cycle states[from..] and which of
/// them the cycle never takes: weak, a class enabled in every state of the
/// cycle; strong, in some state. Empty: the cycle repeated for ever is fair.
std::set<std::uint32_t> starved_classes(const ProtocolSystem& sys, const Counterexample& cx, std::size_t from, Fairness f,
                                        ClassOf of = {}) {
  if (!of) of = [&](std::uint64_t label) { return sys.fairness_class(label); };
  std::set<std::uint32_t> taken, owed;
  for (std::size_t i = from; i < cx.labels.size(); ++i) taken.insert(of(cx.labels[i]));
  for (std::size_t i = from; i < cx.labels.size(); ++i) {
    const auto here = enabled_classes(sys, cx.states[i], of);
    if (f == Fairness::Strong || i == from) {
      owed.insert(here.begin(), here.end());
    } else {
      std::erase_if(owed, [&](std::uint32_t c) { return here.count(c) == 0; });
    }
  }
  if (f == Fairness::None) owed.clear();
  std::set<std::uint32_t> starved;
  for (std::uint32_t c : owed) if (!taken.count(c)) starved.insert(c);
  return starved;
}

/// A lasso of eventually-assembled that is a real fair cycle of the model.
void expect_fair_lasso(const ProtocolSystem& sys, const LivenessOutcome& o, Fairness f) {
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start) << o.reason;
  ASSERT_LT(*o.trace->loop_start, o.trace->length());
  expect_model_run(sys, *o.trace);
  EXPECT_TRUE(starved_classes(sys, *o.trace, *o.trace->loop_start, f).empty()) << "the cycle is not fair";
}

std::size_t count_kind(const Counterexample& cx, std::size_t from, model::StepKind kind) {
  std::size_t n = 0;
  for (std::size_t i = from; i < cx.labels.size(); ++i) n += model::Label::unpack(cx.labels[i]).kind == kind ? 1 : 0;
  return n;
}

/// The shortest cycle of the model, off the goal, with at least `times`
/// steps of `kind` on it, found by a breadth-first search over (state, how
/// many such steps so far) from every state with such a step; as a
/// counterexample whose states[0] is where the cycle starts (not the
/// initial state), loop_start 0. With `keep`, only through states it keeps.
std::optional<Counterexample> shortest_cycle_with(const ProtocolSystem& sys, model::StepKind kind, int times,
                                                  const std::function<bool(const std::vector<std::uint64_t>&)>& keep = {}) {
  using State = std::vector<std::uint64_t>;
  std::map<State, std::vector<std::pair<State, std::uint64_t>>> graph;
  std::deque<State> queue;
  State init(static_cast<std::size_t>(sys.words()));
  sys.initial_state(init.data());
  graph[init];
  queue.push_back(init);
  auto ex = sys.make_expander();
  while (!queue.empty()) {
    const State u = queue.front();
    queue.pop_front();
    if (sys.is_goal(u.data())) continue;
    for (const auto& [w, label] : test::successors_of(sys, *ex, u)) {
      if (sys.is_goal(w.data())) continue;
      if (keep && !(keep(u) && keep(w))) {  // still explored, but no step of the cycle leaves the kept states
        if (!graph.count(w)) { graph[w]; queue.push_back(w); }
        continue;
      }
      if (!graph.count(w)) { graph[w]; queue.push_back(w); }
      graph[u].emplace_back(w, label);
    }
  }
  std::optional<Counterexample> best;
  for (const auto& [start, out] : graph) {
    bool has = false;
    for (const auto& e : out) has = has || model::Label::unpack(e.second).kind == kind;
    if (!has) continue;
    using Node = std::pair<State, int>;
    std::map<Node, std::pair<Node, std::uint64_t>> prev;
    std::deque<Node> q{{start, 0}};
    std::optional<Node> found;
    while (!q.empty() && !found) {
      const Node n = q.front();
      q.pop_front();
      for (const auto& [w, label] : graph[n.first]) {
        const Node m{w, std::min(times, n.second + (model::Label::unpack(label).kind == kind ? 1 : 0))};
        if (prev.count(m)) continue;
        prev[m] = {n, label};
        if (m.first == start && m.second == times) { found = m; break; }
        q.push_back(m);
      }
    }
    if (!found) continue;
    Counterexample cx;
    for (Node n = *found;;) {
      cx.states.push_back(n.first);
      const auto it = prev.find(n);
      if (it == prev.end() || (n.first == start && n.second == 0)) break;
      cx.labels.push_back(it->second.second);
      n = it->second.first;
    }
    std::reverse(cx.states.begin(), cx.states.end());
    std::reverse(cx.labels.begin(), cx.labels.end());
    cx.loop_start = 0;
    if (!best || cx.length() < best->length()) best = std::move(cx);
  }
  return best;
}

TEST(LivenessProtocol, B0FaultFreeFinishesUnderWeakFairness) {
  for (auto strategy : {model::Strategy::SingleEntry, model::Strategy::MultipleEntries}) {
    for (auto variant : {model::Variant::Paper, model::Variant::Hardened}) {
      const LiveRun r = run({.strategy = strategy, .variant = variant});
      ASSERT_TRUE(r.result.exhausted);
      EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds);
      EXPECT_EQ(r.outcome(kEventuallyAssembled).verdict, Verdict::Holds);
      EXPECT_TRUE(r.result.metrics.almost_sure);
      EXPECT_EQ(r.result.metrics.fewest_rounds, 1u);  // one robot, one round
      EXPECT_EQ(r.result.metrics.most_rounds, 1u);
      EXPECT_GE(r.result.metrics.expected_steps, static_cast<double>(*r.result.metrics.fewest_steps));
    }
  }
}

TEST(LivenessProtocol, WithoutFairnessTwoRobotsCanTakeTurnsForEver) {
  // K = 2 and no fairness: some cycle of the competitors never finishes B0.
  const LiveRun r = run({.free_robots = 2, .fairness = Fairness::None, .jostling = false});
  const auto& o = r.outcome(kEventuallyAssembled);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start);
  EXPECT_LT(*o.trace->loop_start, o.trace->length());
  expect_model_run(*r.system, *o.trace);
  EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds);
}

TEST(LivenessProtocol, LostDockingReadyLeavesB0UnassemblableInThePapersFsm) {
  const LiveRun r = run({.faults = "ir-loss:docking-ready", .give_up = model::DockingGiveUp::Off});
  const auto& always = r.outcome(kAlwaysAssemblable);
  ASSERT_EQ(always.verdict, Verdict::Violated);
  ASSERT_TRUE(always.trace);
  const auto& cx = *always.trace;
  ASSERT_FALSE(cx.labels.empty());
  const model::Label last = model::Label::unpack(cx.labels.back());
  EXPECT_FALSE(last.delivered) << "the last step loses MSG-DockingReady";
  EXPECT_EQ(r.outcome(kEventuallyAssembled).verdict, Verdict::Violated);
  EXPECT_FALSE(r.result.metrics.almost_sure);
}

TEST(LivenessProtocol, HardenedVariantFinishesUnderItsFairness) {
  // Without jostling, weak (and so strong) fairness suffices. With jostling
  // a robot may stall every time its turn comes: a stall is the robot's own
  // step, taken on the cycle, so even strong fairness does not rule that
  // livelock out (docs/checker.md, "Liveness").
  for (const char* shape : {"B0", "BL00", "organism2"}) {
    SCOPED_TRACE(shape);
    for (Fairness f : {Fairness::Weak, Fairness::Strong}) {
      const LiveRun r = run({.shape = shape, .variant = model::Variant::Hardened, .free_robots = 2, .fairness = f,
                             .jostling = false});
      ASSERT_TRUE(r.result.exhausted);
      EXPECT_EQ(r.outcome(kEventuallyAssembled).verdict, Verdict::Holds);
      EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds)
          << r.result.stats.states << " states; trace of "
          << (r.outcome(kAlwaysAssemblable).trace ? r.outcome(kAlwaysAssemblable).trace->length() : 0) << " steps";
      EXPECT_TRUE(r.result.metrics.almost_sure);
    }
  }
  const LiveRun stalls = run({.shape = "BL00", .variant = model::Variant::Hardened, .free_robots = 2});
  const auto& o = stalls.outcome(kEventuallyAssembled);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace && o.trace->loop_start);
  expect_model_run(*stalls.system, *o.trace);
  bool stalled = false;
  for (std::size_t i = *o.trace->loop_start; i < o.trace->labels.size(); ++i) {
    stalled = stalled || model::Label::unpack(o.trace->labels[i]).kind == model::StepKind::Stall;
  }
  EXPECT_TRUE(stalled) << "the weakly fair cycle is one of stalls";
}

TEST(LivenessProtocol, MultipleEntriesDockInFewerRoundsThanSingleEntry) {
  // The seed's back and left children can dock at once with two free robots
  // in multiple entries; single entry docks one site at a time.
  const LiveRun single = run({.shape = "B0L0", .strategy = model::Strategy::SingleEntry, .free_robots = 2});
  const LiveRun multiple = run({.shape = "B0L0", .strategy = model::Strategy::MultipleEntries, .free_robots = 2});
  ASSERT_TRUE(single.result.metrics.fewest_rounds && multiple.result.metrics.fewest_rounds);
  EXPECT_EQ(*single.result.metrics.fewest_rounds, 2u);
  EXPECT_EQ(*multiple.result.metrics.fewest_rounds, 1u);
}

TEST(LivenessProtocol, WithTheGiveUpALostDockingReadyIsRetriedAndOnlyAFairLossForEverStopsIt) {
  // B0, paper, MSG-DockingReady may be lost, the default give-up: the robot
  // whose message was lost gives up, recovers and tries again. Completion
  // stays reachable from every state, K = 1 and 2, and nothing deadlocks;
  // eventually-assembled fails only on the lasso that loses the message on
  // every try (the lossy twin of the aligning step serves its class).
  struct Figure {
    int k;
    Fairness fairness;
    std::size_t lasso;
  };
  for (const Figure& fig : {Figure{1, Fairness::Weak, 8}, Figure{1, Fairness::Strong, 17}, Figure{2, Fairness::Weak, 8},
                            Figure{2, Fairness::Strong, 23}}) {
    SCOPED_TRACE("K=" + std::to_string(fig.k) + " " + std::string(to_string(fig.fairness)));
    const LiveRun r = run({.free_robots = fig.k, .faults = "ir-loss:docking-ready", .fairness = fig.fairness, .jostling = false});
    ASSERT_TRUE(r.result.exhausted);
    EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds);
    const auto& o = r.outcome(kEventuallyAssembled);
    expect_fair_lasso(*r.system, o, fig.fairness);
    EXPECT_EQ(o.trace->length(), fig.lasso);
    EXPECT_EQ(*o.trace->loop_start, 1u);
    EXPECT_GE(count_kind(*o.trace, 1, model::StepKind::GiveUp), 1u);
  }
}

TEST(LivenessProtocol, LostDockingReadyWithACompetitorIsALivelockInTheWorldWithBodies) {
  // F11, in the paper's FSM (give-up off). B0, paper, K = 2, MSG-DockingReady
  // may be lost. The robot whose message was lost waits in Docking at the
  // docking position for ever; its body blocks the site, so the competitor
  // keeps hearing MSG-Recruitment and giving up (a collision): a livelock,
  // not a deadlock.
  const Spec lost{.free_robots = 2, .faults = "ir-loss:docking-ready", .jostling = false, .give_up = model::DockingGiveUp::Off};
  for (Fairness f : {Fairness::Weak, Fairness::Strong}) {
    SCOPED_TRACE(to_string(f));
    Spec spec = lost;
    spec.fairness = f;
    const LiveRun r = run(spec);
    ASSERT_TRUE(r.result.exhausted);
    const auto& always = r.outcome(kAlwaysAssemblable);
    ASSERT_EQ(always.verdict, Verdict::Violated);
    ASSERT_EQ(always.trace->length(), 4u);
    EXPECT_FALSE(model::Label::unpack(always.trace->labels.back()).delivered) << "the fourth step loses MSG-DockingReady";
    const auto& o = r.outcome(kEventuallyAssembled);
    expect_fair_lasso(*r.system, o, f);
    EXPECT_EQ(o.trace->length(), 8u);
    EXPECT_EQ(*o.trace->loop_start, 6u);
    EXPECT_FALSE(model::Label::unpack(o.trace->labels[3]).delivered) << "the prefix loses MSG-DockingReady";
    // On the cycle only the competitor moves: it hears the face and gives up.
    EXPECT_EQ(count_kind(*o.trace, 6, model::StepKind::HearRecruitment), 1u);
    EXPECT_EQ(count_kind(*o.trace, 6, model::StepKind::LeaveLocate), 1u);
    // No deadlock: there is always a step.
    CheckDef def;
    def.properties = properties::bit(properties::PropertyId::NoDeadlock);
    const CheckResult safety = breadth_first_search(*r.system, def);
    ASSERT_TRUE(safety.exhausted);
    EXPECT_EQ(safety.outcomes.at(0).verdict, Verdict::Holds);
  }
  // Without bodies (the permissive world) the same loss is a deadlock: the
  // unfinished run stops.
  Spec permissive = lost;
  permissive.world = model::WorldKind::Permissive;
  permissive.fairness = Fairness::Strong;
  const LiveRun p = run(permissive);
  const auto& stop = p.outcome(kEventuallyAssembled);
  ASSERT_EQ(stop.verdict, Verdict::Violated);
  ASSERT_TRUE(stop.trace);
  EXPECT_FALSE(stop.trace->loop_start);
  EXPECT_EQ(stop.trace->length(), 9u);
  expect_model_run(*p.system, *stop.trace);
}

TEST(LivenessProtocol, LostDockingReadyWithTheJostleFaultPinnedFigures) {
  // F10 in the paper's FSM: the same instance with the knock-out (the fault `jostle`): always-assemblable fails
  // in 4 steps; the fair lassos are 11 steps (weak) and 30 steps (strong),
  // both from step 1. (no-deadlock fails too here, for another reason: a
  // lock may close on a robot that stalled at the docking position, and the
  // paper's controller joins only from Docking.)
  const std::pair<Fairness, std::size_t> figures[] = {{Fairness::Weak, 11}, {Fairness::Strong, 30}};
  for (const auto& [f, length] : figures) {
    SCOPED_TRACE(to_string(f));
    const LiveRun r = run({.free_robots = 2, .faults = "ir-loss:docking-ready,jostle", .fairness = f,
                           .give_up = model::DockingGiveUp::Off});
    EXPECT_EQ(r.outcome(kAlwaysAssemblable).trace->length(), 4u);
    const auto& o = r.outcome(kEventuallyAssembled);
    expect_fair_lasso(*r.system, o, f);
    EXPECT_EQ(o.trace->length(), length);
    EXPECT_EQ(*o.trace->loop_start, 1u);
  }
}

TEST(LivenessProtocol, WeakFairnessNeverForcesAStall) {
  // Paper, B0, K = 2, MSG-DockingReady may be lost and robots may stall, no
  // jostling. Fairness ranges over robots' steps and deliveries, never over
  // faults (docs/checker.md, "Liveness").
  // The paper's FSM (give-up off): the robot in Docking waits there for ever.
  const LiveRun r = run({.free_robots = 2, .faults = "ir-loss:docking-ready,stall", .jostling = false,
                         .give_up = model::DockingGiveUp::Off});
  ASSERT_TRUE(r.result.exhausted);
  // The lasso is the stall cycle: a robot hears the face, sees the beacon,
  // stalls and recovers, for ever; it stalls because the run chooses to.
  const auto& o = r.outcome(kEventuallyAssembled);
  expect_fair_lasso(*r.system, o, Fairness::Weak);
  EXPECT_EQ(o.trace->length(), 4u);
  EXPECT_EQ(*o.trace->loop_start, 1u);
  EXPECT_EQ(count_kind(*o.trace, 1, model::StepKind::Stall), 1u);
  // The livelock of a lost MSG-DockingReady: one robot waits in Docking for
  // ever while the other hears the face and gives up. Its stall is enabled
  // in every state of that cycle and never taken. It stays weakly fair: a
  // stall is a fault, owed by no fairness. (When fairness counted faults,
  // that stall was owed and the livelock was excluded.)
  const model::AbstractModel& m = *r.model;
  auto waits_in_docking = [&](const std::vector<std::uint64_t>& state) {
    model::Decoded d;
    m.decode(state.data(), d);
    for (int k = 0; k < m.free_slots(); ++k) {
      const model::FreeRobot& f = m.free_robot(d.free_code[k]);
      if (d.free_code[k] != 0 && f.robot.state == model::SwarmState::Docking && !f.locked) return true;
    }
    return false;
  };
  const auto cycle = shortest_cycle_with(*r.system, model::StepKind::LeaveLocate, 1, waits_in_docking);
  ASSERT_TRUE(cycle);
  EXPECT_EQ(cycle->length(), 2u);  // the competitor hears MSG-Recruitment and gives up
  test::expect_transitions(*r.system, *cycle);
  EXPECT_EQ(count_kind(*cycle, 0, model::StepKind::Stall), 0u);
  auto ex = r.system->make_expander();
  for (std::size_t i = 0; i < cycle->labels.size(); ++i) {
    const auto steps = test::successors_of(*r.system, *ex, cycle->states[i]);
    EXPECT_TRUE(std::any_of(steps.begin(), steps.end(), [](const test::Step& st) {
      return model::Label::unpack(st.second).kind == model::StepKind::Stall;
    })) << "a stall is enabled in state " << i << " of the cycle";
  }
  EXPECT_TRUE(starved_classes(*r.system, *cycle, 0, Fairness::Weak).empty());
  const auto starved_before = starved_classes(*r.system, *cycle, 0, Fairness::Weak, class_counting_faults);
  ASSERT_EQ(starved_before.size(), 1u);
  EXPECT_EQ(*starved_before.begin() >> 24, static_cast<std::uint32_t>(model::StepKind::Stall));
}

TEST(LivenessProtocol, NoFairnessForcesADeathOrLetsAFailedLockServe) {
  // Hardened, B0, K = 1, dock-fail: the lock may fail each time the
  // grantee's repeated MSG-DockingReady arrives. A lock failing for ever
  // while the grantee keeps repeating is a fault repeated for ever, which
  // serves no class: weak fairness excludes it, as it excludes losing every
  // copy, so eventually-assembled holds (it was violated by that one-step
  // cycle, 6 steps from step 5, while a failed lock served the face's class).
  for (Fairness f : {Fairness::Weak, Fairness::Strong}) {
    // The paper's FSM (give-up off); with the give-up the grantee gives up
    // between failed locks, and the cycle of failing and giving up is weakly
    // fair (a lasso of 8 steps), not strongly (measured with check).
    const LiveRun r = run({.variant = model::Variant::Hardened, .faults = "dock-fail", .fairness = f, .jostling = false,
                           .give_up = model::DockingGiveUp::Off});
    ASSERT_TRUE(r.result.exhausted);
    EXPECT_EQ(r.outcome(kEventuallyAssembled).verdict, Verdict::Holds) << to_string(f);
    EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds) << to_string(f);
  }
  // Hardened, B0, K = 2, stall and death, no jostling, strong fairness: the
  // fair lasso has no death on it; the robots stall and release for ever
  // (73 steps from step 1). While a death was owed (enabled whenever a robot
  // aligns, and never on a cycle), every strongly fair cycle came after one:
  // 12 steps from step 4, a robot dying at step 3.
  const LiveRun r = run({.variant = model::Variant::Hardened, .free_robots = 2, .faults = "stall,death",
                         .fairness = Fairness::Strong, .jostling = false});
  const auto& o = r.outcome(kEventuallyAssembled);
  expect_fair_lasso(*r.system, o, Fairness::Strong);
  EXPECT_EQ(o.trace->length(), 73u);
  EXPECT_EQ(*o.trace->loop_start, 1u);
  EXPECT_EQ(count_kind(*o.trace, 0, model::StepKind::Die), 0u);
  EXPECT_GE(count_kind(*o.trace, 1, model::StepKind::Stall), 1u);
}

TEST(LivenessProtocol, MutualExpellingCyclesExistButAreUnfairWithoutJostling) {
  // Paper, B0, K = 2, no jostling, no faults: the two robots can expel each
  // other for ever (each aligns, hears the other's MSG-Expelling and goes
  // back to flocking). That cycle is real, but some robot is aligning in
  // every state of it and its Aligned step (one class: free robots are
  // anonymous, so "the robot in Alignment at this face") is never taken:
  // weak fairness rules it out, and so eventually-assembled holds under weak
  // and strong fairness and fails only without fairness.
  const Spec spec{.free_robots = 2, .jostling = false};
  const LiveRun none = run({.free_robots = 2, .fairness = Fairness::None, .jostling = false});
  const auto cycle = shortest_cycle_with(*none.system, model::StepKind::HearExpelling, 2);
  ASSERT_TRUE(cycle);
  ASSERT_EQ(cycle->states.back(), cycle->states.front());
  EXPECT_EQ(cycle->length(), 6u);  // twice: align beside the other, be expelled, look for the beacon again
  test::expect_transitions(*none.system, *cycle);
  for (const auto& state : cycle->states) EXPECT_FALSE(none.system->is_goal(state.data()));
  EXPECT_EQ(count_kind(*cycle, 0, model::StepKind::HearExpelling), 2u);
  const auto starved = starved_classes(*none.system, *cycle, 0, Fairness::Weak);
  ASSERT_FALSE(starved.empty());
  const auto align_class = static_cast<std::uint32_t>(model::StepKind::Align) << 24;
  EXPECT_TRUE(std::any_of(starved.begin(), starved.end(), [&](std::uint32_t c) { return (c & 0xff000000u) == align_class; }))
      << "the starved class is an Aligned step";
  EXPECT_EQ(none.outcome(kEventuallyAssembled).verdict, Verdict::Violated);
  for (Fairness f : {Fairness::Weak, Fairness::Strong}) {
    Spec fair = spec;
    fair.fairness = f;
    EXPECT_EQ(run(fair).outcome(kEventuallyAssembled).verdict, Verdict::Holds) << to_string(f);
  }
}

TEST(LivenessProtocol, WithTheJostleFaultTheHardenedFaceExpelsWhileItsGranteeStalls) {
  // Hardened, B0, K = 2, with the knock-out (`jostle`): the face is granted to one robot,
  // the other is expelled, the grantee stalls and releases, and round it
  // goes. The stall is the grantee's own step, taken on the cycle, so the
  // cycle is fair even under strong fairness.
  const std::pair<Fairness, std::size_t> figures[] = {{Fairness::Weak, 10}, {Fairness::Strong, 56}};
  for (const auto& [f, length] : figures) {
    SCOPED_TRACE(to_string(f));
    const LiveRun r = run({.variant = model::Variant::Hardened, .free_robots = 2, .faults = "jostle", .fairness = f});
    const auto& o = r.outcome(kEventuallyAssembled);
    expect_fair_lasso(*r.system, o, f);
    EXPECT_EQ(o.trace->length(), length);
    EXPECT_EQ(*o.trace->loop_start, 1u);
    EXPECT_GE(count_kind(*o.trace, 1, model::StepKind::HearExpelling), 1u);
    EXPECT_GE(count_kind(*o.trace, 1, model::StepKind::Stall), 1u);
    EXPECT_GE(count_kind(*o.trace, 1, model::StepKind::ReceiveRelease), 1u);
  }
}

TEST(LivenessProtocol, HardenedVariantFinishesUnderWeakFairnessInBothStrategies) {
  // The documented assumption (--no-jostling, weak fairness), both
  // strategies, organism 1 and organism 2, K = 2, no faults.
  for (auto strategy : {model::Strategy::SingleEntry, model::Strategy::MultipleEntries}) {
    for (const char* shape : {"organism1", "organism2"}) {
      SCOPED_TRACE(std::string(shape) + " " + std::string(model::to_string(strategy)));
      const LiveRun r = run({.shape = shape, .strategy = strategy, .variant = model::Variant::Hardened, .free_robots = 2,
                             .jostling = false});
      ASSERT_TRUE(r.result.exhausted);
      EXPECT_EQ(r.outcome(kEventuallyAssembled).verdict, Verdict::Holds);
      EXPECT_EQ(r.outcome(kAlwaysAssemblable).verdict, Verdict::Holds);
    }
  }
}

// The liveness graph keeps the memory limit ahead (issue 27, item 5;
// checker/src/graph_memory.hpp): a limit the process has passed stops it at
// once, and so does a limit that would hold the complete graph but not the
// compressed rows built beside its edge lists, nor the analysis after them.
// Either way the verdict is incomplete, naming the memory limit.
TEST(LivenessProtocol, TheGraphStopsIncompleteBeforeItPassesTheMemoryLimit) {
  Spec s;
  s.shape = "organism1";
  const LiveRun full = run(s);
  ASSERT_TRUE(full.result.exhausted);
  ASSERT_NE(full.outcome(kEventuallyAssembled).verdict, Verdict::Incomplete);
  LivenessDef what;
  what.fairness = s.fairness;
  for (const std::size_t limit : {std::size_t{1}, detail::resident_bytes() + full.result.stats.graph_bytes}) {
    CheckDef def;
    def.max_memory_bytes = limit;
    const LivenessResult r = check_liveness(*full.system, def, what);
    EXPECT_FALSE(r.exhausted) << limit;
    EXPECT_EQ(r.incomplete_reason, "memory limit reached") << limit;
    ASSERT_FALSE(r.outcomes.empty());
    for (const LivenessOutcome& o : r.outcomes) EXPECT_EQ(o.verdict, Verdict::Incomplete) << o.property;
  }
}

}  // namespace
}  // namespace morphcheck::checker
