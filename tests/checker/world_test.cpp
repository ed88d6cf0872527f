// The exclusive world (docs/model-semantics.md, "The world", bodies on the grid) against the
// permissive one: what bodies rule out, what they leave, and the faults
// that only bodies make meaningful. Counts and lengths are pinned.

#include <gtest/gtest.h>

#include <algorithm>

#include "check_fixture.hpp"
#include "morphcheck/model/label.hpp"
#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

bool has_step(const checker::Counterexample& cx, auto&& pred) {
  return std::any_of(cx.labels.begin(), cx.labels.end(), [&](std::uint64_t bits) { return pred(model::Label::unpack(bits)); });
}

TEST(World, BodiesRuleOutThePaperDoubleDocking) {
  // A robot in the docking position covers the beacon and the position
  // itself: the second robot can neither see the beacon nor align.
  for (model::Strategy s : {kSingle, kMultiple}) {
    const auto props = properties::bit(PropertyId::NoDoubleDocking);
    EXPECT_EQ(run_check({.shape = "organism2", .strategy = s, .free_robots = 2, .properties = props, .world = kPermissive})
                  .verdict(PropertyId::NoDoubleDocking), Verdict::Violated);
    EXPECT_EQ(run_check({.shape = "organism2", .strategy = s, .free_robots = 2, .properties = props})
                  .verdict(PropertyId::NoDoubleDocking), Verdict::Holds);
  }
}

TEST(World, ThePhantomLockRemainsUnderTheJostleFault) {
  // f1 sends MSG-DockingReady, is knocked out of the docking position into
  // Recover (the fault `jostle`) and backs away; the lock then closes on nothing.
  const CheckRun run = run_check({.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "jostle"});
  const auto& o = run.outcome(PropertyId::LockOnSender);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 9u);
  EXPECT_TRUE(has_step(*o.trace, [](const model::Label& l) { return l.kind == model::StepKind::Stall; }));
  const model::Label last = model::Label::unpack(o.trace->labels.back());
  EXPECT_EQ(last.kind, model::StepKind::ReceiveDockingReady);
  EXPECT_TRUE(last.phantom);
  EXPECT_FALSE(last.in_position);
  EXPECT_EQ(run.verdict(PropertyId::ShapeCorrect), Verdict::Holds);
  EXPECT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Holds);
  EXPECT_EQ(run.outcome(PropertyId::NoDeadlock).trace->length(), 9u);
}

TEST(World, WithoutTheKnockOutThePaperVariantHoldsAtTwoCompetitors) {
  // The default jostle stalls robots at the approach cell only: nobody is
  // knocked out of the docking position, so no lock closes on an empty one.
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = "organism2", .strategy = s, .free_robots = 2});
    EXPECT_TRUE(run.all_hold()) << model::to_string(s);
  }
}

TEST(World, GoldenStateCountsWithBodies) {
  struct Golden {
    const char* shape; model::Strategy strategy; int k; bool keep_cell; const char* faults;
    std::uint64_t states, transitions;
  };
  const Golden cases[] = {
      {"B0", kSingle, 1, true, "none", 12, 15},
      {"organism2", kSingle, 1, true, "none", 371, 888},
      {"organism2", kMultiple, 1, true, "none", 10336, 27675},
      {"organism2", kSingle, 2, true, "none", 6900, 24715},
      {"organism2", kSingle, 2, false, "none", 5835, 20868},
      {"organism2", kSingle, 2, true, "jostle", 17511, 61651},
      {"organism2", kSingle, 2, false, "jostle", 12750, 45102},
  };
  for (const Golden& g : cases) {
    SCOPED_TRACE(std::string(g.shape) + " K=" + std::to_string(g.k) + " " + g.faults);
    const CheckRun run = run_check({.shape = g.shape, .strategy = g.strategy, .free_robots = g.k, .faults = g.faults,
                                    .stalled_keep_cell = g.keep_cell});
    EXPECT_TRUE(run.result.exhausted);
    EXPECT_EQ(run.result.stats.states, g.states);
    EXPECT_EQ(run.result.stats.transitions, g.transitions);
  }
}

TEST(World, ALostDockingReadyStillDeadlocksAlone) {
  const CheckRun run = run_check({.shape = "B0", .faults = "ir-loss:docking-ready"});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 6u);
}

/// Wraps the protocol system to flag, as a step "violation", any lock that
/// pushes a free body out of the cell it fills.
class PushWatch final : public checker::TransitionSystem {
 public:
  static constexpr checker::PropertyMask kPush = 1;
  explicit PushWatch(const checker::ProtocolSystem& inner) : inner_(inner) {}
  int words() const override { return inner_.words(); }
  void initial_state(std::uint64_t* out) const override { inner_.initial_state(out); }
  checker::PropertyMask properties() const override { return kPush; }
  checker::PropertyMask deadlock_property() const override { return 0; }
  std::unique_ptr<checker::Expander> make_expander() const override {
    struct Ex final : checker::Expander {
      std::unique_ptr<checker::Expander> inner;
      checker::Expansion expand(const std::uint64_t* state, checker::SuccessorVisitor& visit, checker::PropertyMask) override {
        struct Flag final : checker::SuccessorVisitor {
          checker::SuccessorVisitor& out;
          explicit Flag(checker::SuccessorVisitor& o) : out(o) {}
          void operator()(const std::uint64_t* s, std::uint64_t label, checker::PropertyMask) override {
            out(s, label, model::Label::unpack(label).pushed > 0 ? kPush : 0);
          }
        } flag(visit);
        checker::Expansion e = inner->expand(state, flag, 0);
        e.state_violations = 0;
        return e;
      }
    };
    auto ex = std::make_unique<Ex>();
    ex->inner = inner_.make_expander();
    return ex;
  }

 private:
  const checker::ProtocolSystem& inner_;
};

TEST(World, ParallelDockingPushesTheRobotThatIsAligningInsteadOfOverlapping) {
  // BBLL0000L0: robot 4's approach cell is robot 5's docking cell. With
  // bodies, a robot aligning there blocks robot 5's site, and a stale lock
  // into that cell (a phantom: it needs the fault `jostle`) pushes it out:
  // a stall, not an overlap.
  const std::string sequence = "BBLL0000L0";
  const CheckRun run = run_check({.shape = sequence, .strategy = kMultiple, .free_robots = 2, .faults = "jostle"});
  EXPECT_EQ(run.verdict(PropertyId::NoOverlap), Verdict::Holds);
  const PushWatch watch(*run.system);
  checker::CheckDef def;
  const checker::CheckResult pushes = checker::breadth_first_search(watch, def);
  ASSERT_EQ(pushes.outcomes.size(), 1u);
  EXPECT_EQ(pushes.outcomes[0].verdict, Verdict::Violated);
  ASSERT_TRUE(pushes.outcomes[0].trace);
  const model::Label push = model::Label::unpack(pushes.outcomes[0].trace->labels.back());
  EXPECT_EQ(push.kind, model::StepKind::ReceiveDockingReady);
  EXPECT_EQ(run.model->instance().target.display_name(run.model->sites()[push.site].recruiter), "0");
}

TEST(World, CrosstalkLocksTheNeighbouringFace) {
  // Multiple entries: the seed recruits on three faces; a MSG-DockingReady
  // for one is also heard on its neighbour, which locks on nothing.
  EXPECT_TRUE(run_check({.shape = "organism2", .strategy = kMultiple}).all_hold());
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .faults = "crosstalk"});
  const auto& o = run.outcome(PropertyId::LockOnSender);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 5u);
  EXPECT_TRUE(has_step(*o.trace, [](const model::Label& l) { return l.crosstalk; }));
  // Single entry opens one face at a time: nothing to cross over to.
  EXPECT_TRUE(run_check({.shape = "organism2", .strategy = kSingle, .faults = "crosstalk"}).all_hold());
}

TEST(World, HardenedIgnoresCrosstalkByItsFaceTags) {
  const CheckRun run = run_check({.shape = "organism2", .strategy = kMultiple, .variant = model::Variant::Hardened,
                                  .faults = "crosstalk"});
  EXPECT_TRUE(run.all_hold());
  const CheckRun plain = run_check({.shape = "organism2", .strategy = kMultiple, .variant = model::Variant::Hardened});
  // The ignored copies are transitions that change nothing.
  EXPECT_EQ(run.result.stats.states, plain.result.stats.states);
  EXPECT_GT(run.result.stats.transitions, plain.result.stats.transitions);
}

TEST(World, ADeadRobotBlocksItsSiteForEver) {
  EXPECT_TRUE(run_check({.shape = "B0"}).all_hold());
  const CheckRun run = run_check({.shape = "B0", .faults = "death"});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 6u);
  EXPECT_TRUE(has_step(*o.trace, [](const model::Label& l) { return l.kind == model::StepKind::Die; }));
}

TEST(World, LockOnSenderCatchesALockWithoutARobotInPosition) {
  // The planted bug locks on MSG-InRange, while the robot is still at the
  // approach cell.
  EXPECT_TRUE(run_check({.shape = "B0"}).all_hold());
  const CheckRun run = run_check({.shape = "B0", .mutation = model::Mutation::LockOnInRange});
  const auto& o = run.outcome(PropertyId::LockOnSender);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  EXPECT_EQ(o.trace->length(), 4u);
  const reports::Trace t = reports::build_trace(*run.system, *o.trace, PropertyId::LockOnSender, "B0");
  EXPECT_EQ(t.violation, "the lock on robot 0's back face closed with no robot in its docking position: the organism "
                         "counts a robot that is not there");
}

TEST(World, HardenedHoldsWithBodiesAndStaleCopies) {
  // Stale copies of MSG-InRange and MSG-DockingReady may arrive after their
  // sender changed state; the hardened recruiter locks only on a robot in
  // the docking position and lets a grant to a silent robot lapse.
  for (model::Strategy s : {kSingle, kMultiple}) {
    const CheckRun run = run_check({.shape = "organism2", .strategy = s, .variant = model::Variant::Hardened,
                                    .free_robots = 2, .faults = "stall"});
    EXPECT_TRUE(run.all_hold()) << model::to_string(s);
  }
}

TEST(Faults, EveryAcceptedFaultAddsTransitions) {
  // A fault is an environment event; even where the protocol absorbs it,
  // it is a step of the model.
  struct Case { model::Variant variant; const char* faults; };
  const Case cases[] = {
      {model::Variant::Paper, "ir-loss:in-range"},      {model::Variant::Paper, "ir-loss:docking-ready"},
      {model::Variant::Paper, "ir-loss:expelling"},     {model::Variant::Paper, "ir-loss:recruitment"},
      {model::Variant::Paper, "bus-loss"},              {model::Variant::Paper, "stall"},
      {model::Variant::Paper, "dock-fail"},             {model::Variant::Paper, "crosstalk"},
      {model::Variant::Paper, "death"},                 {model::Variant::Hardened, "ir-loss:in-range"},
      {model::Variant::Hardened, "ir-loss:docking-ready"}, {model::Variant::Hardened, "ir-loss:grant"},
      {model::Variant::Hardened, "ir-loss:release"},    {model::Variant::Hardened, "ir-loss:expelling"},
      {model::Variant::Hardened, "ir-loss:recruitment"}, {model::Variant::Hardened, "bus-loss"},
      {model::Variant::Hardened, "dock-fail"},          {model::Variant::Hardened, "crosstalk"},
      {model::Variant::Hardened, "death"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(model::to_string(c.variant)) + " " + c.faults);
    // Release needs a stall to be sent at all.
    const std::string with = std::string(c.faults) + (std::string(c.faults) == "ir-loss:release" ? ",stall" : "");
    const std::string without = std::string(c.faults) == "ir-loss:release" ? "stall" : "none";
    const auto strategy = std::string(c.faults) == "crosstalk" || std::string(c.faults) == "bus-loss" ? kMultiple : kSingle;
    const CheckRun a = run_check({.shape = "BB0L00", .strategy = strategy, .variant = c.variant, .free_robots = 2,
                                  .faults = without, .properties = 0});
    const CheckRun b = run_check({.shape = "BB0L00", .strategy = strategy, .variant = c.variant, .free_robots = 2,
                                  .faults = with, .properties = 0});
    EXPECT_GT(b.result.stats.transitions, a.result.stats.transitions);
  }
}

TEST(Faults, AFaultTheVariantCannotHaveIsRefused) {
  EXPECT_THROW(
      {
        try {
          run_check({.shape = "B0", .faults = "ir-loss:grant"});
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "fault 'ir-loss:grant' cannot happen: the paper variant never sends MSG-Grant");
          throw;
        }
      },
      std::invalid_argument);
  // `ir-loss` alone means every kind the variant sends.
  EXPECT_EQ(model::to_string(model::faults_for({}, model::parse_faults("ir-loss"))), "ir-loss");
  EXPECT_FALSE(model::faults_for({}, model::parse_faults("ir-loss")).loses(model::Message::Grant));
}

}  // namespace
}  // namespace morphcheck::testing
