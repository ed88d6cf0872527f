// The conformance monitor (docs/simulation.md, "Conformance"): a clean run
// of the real controller in Box2D takes only steps of the abstract model,
// the same seed gives the same per-rule counts, and a rule the model is
// made to lack shows up as a missing step.
#include <gtest/gtest.h>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/conformance.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "small_experiment.hpp"

namespace morphcheck::sim {
namespace {

ExperimentConfig small(model::Strategy strategy, std::uint64_t seed = 7) {
  return small_experiment(strategy, seed, 1200.0);
}

// Runs until the shape is finished (the monitor's part ends there) or time is up.
ConformanceReport checked_run(const ExperimentConfig& c, ConformanceOptions options = {}) {
  Experiment e(c);
  ConformanceMonitor monitor(e, std::move(options));
  while (e.step()) {
    monitor.observe();
    if (e.cycles().front().finished_s) break;
  }
  return monitor.finish();
}

std::string missing_text(const ConformanceReport& r) {
  std::string out;
  for (const MissingStep& m : r.missing) out += m.changes + "\n";
  return out;
}

// With `stall`, the model's Docking may stall, as the controller's
// stuck-docking give-up does in every BB00 run without it.
TEST(Conformance, ACleanRunTakesOnlyStepsOfTheModel) {
  ExperimentConfig c = small(model::Strategy::SingleEntry);
  c.faults.stall = true;
  const ConformanceReport r = checked_run(c);
  // The rules one witness path of each change took, seed 7 (pinned: the run is deterministic).
  const std::map<std::string, std::uint64_t> expected{
      {"align", 6},          {"hear-recruitment", 8},   {"leave-locate", 2},      {"receive-docking-ready", 2},
      {"receive-in-range", 2}, {"receive-info", 2},     {"recover", 4},           {"see-beacon", 6},
      {"sense-lock:Docking", 2}, {"stall:Docking", 4},  {"start-recruitment", 2}, {"timer-expires", 1}};
  EXPECT_EQ(r.taken, expected);
  EXPECT_TRUE(r.missing.empty()) << missing_text(r);
  EXPECT_TRUE(r.incomplete.empty());
  EXPECT_EQ(r.cycles_checked, 1);
  EXPECT_EQ(r.cycles_complete, 1);
  EXPECT_EQ(r.explained, r.changes);
  EXPECT_GT(r.changes, 0u);
}

TEST(Conformance, TheSameSeedGivesTheSameCounts) {
  const ConformanceReport a = checked_run(small(model::Strategy::MultipleEntries));
  const ConformanceReport b = checked_run(small(model::Strategy::MultipleEntries));
  EXPECT_EQ(a.taken, b.taken);
  EXPECT_EQ(a.changes, b.changes);
  EXPECT_EQ(a.offered, b.offered);
}

TEST(Conformance, AStepTheModelLacksIsReported) {
  ConformanceOptions o;
  o.omit = [](const model::Label& l) { return l.kind == model::StepKind::SeeBeacon; };
  const ConformanceReport r = checked_run(small(model::Strategy::SingleEntry), o);
  ASSERT_FALSE(r.missing.empty());
  const MissingStep& m = r.missing.front();
  EXPECT_NE(m.changes.find("-> Alignment at robot 0's back face"), std::string::npos) << m.changes;
  ASSERT_EQ(m.robots.size(), 1u);
  EXPECT_GT(m.time_s, 0.0);
  EXPECT_FALSE(r.taken.contains("see-beacon"));
}

TEST(Conformance, RuleNamesSayWhoseStepAndWhichOutcome) {
  model::Label stall{model::StepKind::Stall};
  model::FreeRobot docking;
  docking.present = true;
  docking.robot.state = model::SwarmState::Docking;
  EXPECT_EQ(conformance_rule_name(stall, &docking), "stall:Docking");
  model::Label lock{model::StepKind::ReceiveDockingReady};
  lock.lock_closed = false;
  EXPECT_EQ(conformance_rule_name(lock, nullptr), "receive-docking-ready:lock-failed");
  model::Label seen{model::StepKind::SeeBeacon};
  seen.delivered = false;
  EXPECT_EQ(conformance_rule_name(seen, &docking), "see-beacon:lost");
}

}  // namespace
}  // namespace morphcheck::sim
