// The conformance monitor (docs/simulation.md, "Conformance"): a clean run
// of the real controller in Box2D takes only steps of the abstract model,
// the same seed gives the same per-rule counts, and a rule the model is
// made to lack shows up as a missing step.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/conformance.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "morphcheck/sim/fault_injector.hpp"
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
      {"sense-lock:Docking", 2}, {"stall:Docking:give-up", 4},  {"start-recruitment", 2}, {"timer-expires", 1}};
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

// The paper's experiment (40 robots, the 8 m arena), 300 s, checked throughout.
ConformanceReport arena_run(const char* shape, model::Strategy strategy, std::uint64_t seed, model::FaultSet faults) {
  ExperimentConfig c;
  c.target = organisms::resolve_shape(shape).tree;
  c.protocol.strategy = strategy;
  c.faults = faults;
  c.seed = seed;
  c.time_limit_s = 300.0;
  Experiment e(c);
  ConformanceMonitor monitor(e);
  while (e.step()) monitor.observe();
  return monitor.finish();
}

bool has_missing(const ConformanceReport& r, const std::string& change) {
  return std::any_of(r.missing.begin(), r.missing.end(), [&](const MissingStep& m) { return m.changes == change; });
}

// Organism 1, multiple entries, seed 3: body 27 enters Alignment at
// (-10.2, 37.8) cm, between robot 2's back face (beacon north) and its right
// face (west). Its front is nearer the right face's centre, but it stands on
// the back face's line (45 degrees off it, inside the beacon's cone; 66
// degrees off the right face's, outside): it aligns at the back face. (The
// face nearest its front gave "right", and made its MSG-Expelling, heard by
// body 23 at the back face 7 s later, a message across faces.) It then
// docks at the right face, a step the model lacks.
TEST(Conformance, AnAligningRobotsSiteIsTheApproachLineItStandsOn) {
  const ConformanceReport r = arena_run("organism1", model::Strategy::MultipleEntries, 3, {});
  EXPECT_TRUE(has_missing(r, "body 27: Alignment at robot 2's back face -> Docking at robot 2's right face")) << missing_text(r);
  // Body 23, at the back face, obeys body 27's MSG-Expelling at 237.5 s: a competitor at its own face.
  for (const MissingStep& m : r.missing) EXPECT_GT(std::abs(m.time_s - 237.5), 0.05) << m.changes;
}

// Organism 1, single entry, dock-fail, seed 1: body 6's lock fails, it gives
// up after 10 s in Docking, recovers, aligns again at the same face and
// docks. With the model's give-up (after-delivery, the default) the failed
// lock has used up its MSG-DockingReady, so the give-up is the model's step
// `give-up`, not a missing one (it was, before the give-up was a rule).
TEST(Conformance, AGiveUpAfterAFailedLockIsTheModelsStep) {
  model::FaultSet faults;
  faults.dock_fail = true;
  const ConformanceReport r = arena_run("organism1", model::Strategy::SingleEntry, 1, faults);
  for (const MissingStep& m : r.missing) {
    EXPECT_EQ(m.changes.find("stuck-docking give-up"), std::string::npos) << missing_text(r);
  }
  for (const MissingStep& m : r.missing) {
    EXPECT_EQ(m.changes.find("-> organism"), std::string::npos) << missing_text(r);
  }
}

// The `death` fault strikes a free robot in any state: the rates of
// docs/simulation.md (1e-6 per robot and period) kill about one robot in
// eight 300 s runs, and free robots spend 1.1 % of their time in Alignment,
// 0.5 % in Docking, 0.15 % in Recover, so the bench's 144 death runs saw
// none there. Here the death is put where it is wanted: the first robot to
// enter the state dies at once, and physics takes the model's die rule.
ConformanceReport death_in(model::SwarmState state) {
  ExperimentConfig c = small(model::Strategy::SingleEntry);
  c.faults.death = true;
  c.faults.stall = true;  // the give-up in Docking is then the model's stall
  Experiment e(c);
  RuleFaults deaths;
  e.world().set_fault_injector(&deaths);
  ConformanceMonitor monitor(e);
  while (e.step() && deaths.deaths.empty()) {
    monitor.observe();
    for (BodyId b = 0; b < 8; ++b) {
      const model::Robot& r = e.controller(b).robot();
      if (!r.in_organism() && r.swarm().state == state) deaths.deaths.push_back({b, e.world().steps()});
    }
  }
  for (int i = 0; i < 20 && e.step(); ++i) monitor.observe();
  return monitor.finish();
}

TEST(Conformance, ADeathCanStrikeInAlignmentDockingAndRecover) {
  for (const auto state : {model::SwarmState::Alignment, model::SwarmState::Docking, model::SwarmState::Recover}) {
    const ConformanceReport r = death_in(state);
    const std::string rule = fmt::format("die:{}", model::to_string(state));
    EXPECT_EQ(r.taken.count(rule) ? r.taken.at(rule) : 0u, 1u) << rule << "\n" << missing_text(r);
    EXPECT_TRUE(r.missing.empty()) << rule << "\n" << missing_text(r);
  }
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
