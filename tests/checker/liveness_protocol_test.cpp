// The liveness engine on the protocol model. The counts pinned here are
// those of today's abstract model; the lead engineer's rework of the model
// (bodies on the grid, worlds) may change them: update the numbers, not the
// verdicts, unless the model change is meant to change a verdict.

#include <gtest/gtest.h>

#include <algorithm>

#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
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
  struct Collect final : SuccessorVisitor {
    int words;
    std::vector<std::pair<std::vector<std::uint64_t>, std::uint64_t>> out;
    explicit Collect(int w) : words(w) {}
    void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask) override {
      out.emplace_back(std::vector<std::uint64_t>(s, s + words), label);
    }
  };
  std::vector<std::uint64_t> init(static_cast<std::size_t>(sys.words()));
  sys.initial_state(init.data());
  ASSERT_EQ(cx.states.front(), init);
  auto ex = sys.make_expander();
  for (std::size_t i = 0; i < cx.labels.size(); ++i) {
    Collect c(sys.words());
    ex->expand(cx.states[i].data(), c, 0);
    const auto step = std::make_pair(cx.states[i + 1], cx.labels[i]);
    EXPECT_NE(std::find(c.out.begin(), c.out.end(), step), c.out.end()) << "step " << i << " is not a transition";
  }
  if (cx.loop_start) {
    EXPECT_EQ(cx.states.back(), cx.states[*cx.loop_start]);
  }
  for (const auto& s : cx.states) EXPECT_FALSE(sys.is_goal(s.data()));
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

TEST(LivenessProtocol, LostDockingReadyLeavesB0UnassemblableInThePaperVariant) {
  const LiveRun r = run({.faults = "ir-loss:docking-ready"});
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

}  // namespace
}  // namespace morphcheck::checker
