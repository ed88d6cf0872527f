// The protocol controller end to end: robots running the core's facade
// (model::Robot) assemble a small shape in Box2D, repeatably; and a change
// to the core (a planted mutation) changes what the simulation does, which
// shows the protocol's rules live in the core and not in sim/.
#include <gtest/gtest.h>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "small_experiment.hpp"

namespace morphcheck::sim {
namespace {

ExperimentConfig small(model::Strategy strategy, std::uint64_t seed = 7) {
  return small_experiment(strategy, seed, 3600.0);
}

TEST(ProtocolScenario, ThreeRobotsAssembleBySingleEntry) {
  Experiment e(small(model::Strategy::SingleEntry));
  e.run();
  ASSERT_FALSE(e.cycles().empty());
  const CycleResult& c = e.cycles().front();
  ASSERT_TRUE(c.seed_s.has_value());
  ASSERT_TRUE(c.finished_s.has_value()) << "time " << e.world().time_s();
  EXPECT_EQ(c.dockings, 2);
  EXPECT_TRUE(c.disassembled_s.has_value());
}

TEST(ProtocolScenario, ThreeRobotsAssembleByMultipleEntries) {
  Experiment e(small(model::Strategy::MultipleEntries));
  e.run();
  ASSERT_TRUE(e.cycles().front().finished_s.has_value()) << "time " << e.world().time_s();
  EXPECT_EQ(e.cycles().front().dockings, 2);
}

TEST(ProtocolScenario, TheHardenedVariantAssemblesToo) {
  ExperimentConfig c = small(model::Strategy::MultipleEntries);
  c.protocol.variant = model::Variant::Hardened;
  Experiment e(c);
  e.run();
  ASSERT_TRUE(e.cycles().front().finished_s.has_value()) << "time " << e.world().time_s();
}

TEST(ProtocolScenario, TheSameSeedGivesTheSameRun) {
  Experiment a(small(model::Strategy::SingleEntry));
  Experiment b(small(model::Strategy::SingleEntry));
  a.run();
  b.run();
  EXPECT_EQ(a.world().trajectory_hash(), b.world().trajectory_hash());
  EXPECT_EQ(a.world().steps(), b.world().steps());
  ASSERT_EQ(a.events().size(), b.events().size());
  for (std::size_t i = 0; i < a.events().size(); ++i) EXPECT_EQ(a.events()[i].time_s, b.events()[i].time_s);
  Experiment other(small(model::Strategy::SingleEntry, 8));
  other.run();
  EXPECT_NE(a.world().trajectory_hash(), other.world().trajectory_hash());
}

TEST(ProtocolScenario, TwoCyclesAssembleTwice) {
  ExperimentConfig c = small(model::Strategy::MultipleEntries);
  c.cycles = 2;
  Experiment e(c);
  e.run();
  ASSERT_EQ(e.cycles().size(), 2u);
  EXPECT_TRUE(e.cycles()[1].finished_s.has_value());
  EXPECT_GT(*e.cycles()[1].seed_s, *e.cycles()[0].disassembled_s);
}

// Disassembly is the core's (table 2, #5 and #6): the experiment only
// switches the organism to Disassembly; each robot then waits for its
// children's MSG-UnDocked, undocks, backs off and tells its parent. Every
// child's message frees a face of its parent, so the chain comes apart
// leaves first and the seed leaves the socket last.
TEST(ProtocolScenario, DisassemblyIsTheCoresByMsgUnDocked) {
  for (model::Variant variant : {model::Variant::Paper, model::Variant::Hardened}) {
    ExperimentConfig c = small(model::Strategy::SingleEntry);
    c.protocol.variant = variant;
    Experiment e(c);
    e.run();
    ASSERT_TRUE(e.cycles().front().disassembled_s.has_value()) << "time " << e.world().time_s();
    const ExperimentTotals t = e.totals();
    EXPECT_EQ(t.undockings, 3);
    EXPECT_EQ(t.undocked_heard, 2);  // the child's and the grandchild's
    EXPECT_EQ(t.children_lost, 0);
    EXPECT_EQ(e.cycles().front().undockings, 3);
    BodyId seed = kNoBody;
    std::vector<BodyId> undocked;
    for (const ExperimentEvent& ev : e.events()) {
      if (ev.kind == ExperimentEvent::Kind::SeedChosen) seed = ev.robot;
      if (ev.kind == ExperimentEvent::Kind::RobotUndocked) undocked.push_back(ev.robot);
    }
    ASSERT_EQ(undocked.size(), 3u);
    EXPECT_EQ(undocked.back(), seed);
    // The first to go was the last to dock: the leaf.
    BodyId last_docked = kNoBody;
    for (const ExperimentEvent& ev : e.events()) {
      if (ev.kind == ExperimentEvent::Kind::RobotDocked) last_docked = ev.robot;
    }
    EXPECT_EQ(undocked.front(), last_docked);
    for (BodyId id = 0; id < static_cast<BodyId>(c.robots); ++id) {
      EXPECT_FALSE(e.controller(id).robot().in_organism()) << id;
      for (Face f : kFaces) EXPECT_EQ(e.world().link(id, f).latch, LatchState::open) << id;
    }
  }
}

/// Robots that left the organism with a child still welded to them.
int premature_undockings(model::Variant variant) {
  ExperimentConfig c = small(model::Strategy::MultipleEntries);
  c.target = organisms::resolve_shape("organism2").tree;
  c.robots = 16;
  c.protocol.variant = variant;
  Experiment e(c);
  e.run();
  EXPECT_TRUE(e.cycles().front().disassembled_s.has_value()) << model::to_string(variant);
  return e.cycles().front().premature_undockings;
}

// The variants' disassembly rules differ, and physics shows it: under
// `paper` a 1-byte MSG-UnDocked names no sender, so organism 2's robot 6
// hears a leaf's MSG-UnDocked on the diagonal, takes it for its own child's
// and undocks with robot 7 still welded to its back; `hardened` frees a
// face only on its own child's message and takes the organism apart in order.
TEST(ProtocolScenario, AnOverheardMsgUnDockedLetsAPaperRobotGoBeforeItsChild) {
  EXPECT_GT(premature_undockings(model::Variant::Paper), 0);
  EXPECT_EQ(premature_undockings(model::Variant::Hardened), 0);
}

ExperimentConfig two_shapes(std::uint64_t seed) {
  ExperimentConfig c = small(model::Strategy::MultipleEntries, seed);
  c.shapes = {organisms::resolve_shape("BB00").tree, organisms::resolve_shape("B0L0").tree};
  c.cycles = 2;
  return c;
}

// The paper's seed chooses a new shape each cycle: here from {BB00, B0L0},
// drawn from the run's own stream. Seed 8 draws BB00 and then B0L0: the
// swarm assembles the chain, the core takes it apart, and the next seed
// grows the other shape (its robots learn it from the organism information).
TEST(ProtocolScenario, ANewShapeInTheNextCycle) {
  Experiment e(two_shapes(8));
  e.run();
  ASSERT_EQ(e.cycles().size(), 2u);
  EXPECT_EQ(e.cycles()[0].shape, 0);
  EXPECT_EQ(e.cycles()[1].shape, 1);
  for (const CycleResult& c : e.cycles()) {
    EXPECT_TRUE(c.finished_s.has_value()) << "cycle " << c.cycle << ", time " << e.world().time_s();
    EXPECT_TRUE(c.disassembled_s.has_value()) << "cycle " << c.cycle;
    EXPECT_EQ(c.dockings, 2);
    EXPECT_EQ(c.undockings, 3);
  }
  EXPECT_EQ(e.totals().undocked_heard, 4);
  // Cycle 2 grew B0L0: the seed has a child on its back and one on its left.
  int seen = 0;
  Experiment again(two_shapes(8));
  again.run([&](const ExperimentEvent& ev) {
    if (ev.kind != ExperimentEvent::Kind::ShapeFinished || ev.cycle != 2) return;
    EXPECT_EQ(ev.shape, 1);
    for (BodyId id = 0; id < 8; ++id) {
      const model::Robot& r = again.controller(id).robot();
      if (!r.in_organism() || !again.controller(id).is_seed()) continue;
      ++seen;
      EXPECT_EQ(r.shape(), 1);
      EXPECT_EQ(r.organism().face(organisms::Side::Back).status, model::FaceStatus::Filled);
      EXPECT_EQ(r.organism().face(organisms::Side::Left).status, model::FaceStatus::Filled);
    }
  });
  EXPECT_EQ(seen, 1);
  // The same seed, the same shapes and the same trajectory; another seed another.
  EXPECT_EQ(again.world().trajectory_hash(), e.world().trajectory_hash());
  EXPECT_EQ(again.events().size(), e.events().size());
  Experiment other(two_shapes(10));
  other.run();
  EXPECT_NE(other.world().trajectory_hash(), e.world().trajectory_hash());
}

/// Beacons lit on organism robots when the shape is finished.
int beacons_lit_at_finish(model::Mutation mutation) {
  ExperimentConfig c = small(model::Strategy::MultipleEntries);
  c.protocol.mutation = mutation;
  Experiment e(c);
  int lit = -1;
  e.run([&](const ExperimentEvent& ev) {
    if (ev.kind != ExperimentEvent::Kind::ShapeFinished) return;
    lit = 0;
    for (BodyId id = 0; id < static_cast<BodyId>(c.robots); ++id) {
      if (e.controller(id).robot().in_organism() && e.world().beacons(id) != 0) ++lit;
    }
  });
  return lit;
}

// The core change shows up in the simulation: with the checker's planted
// BeaconStaysOn bug (model/, the recruiter never switches its beacon off
// after the lock) the simulated recruiters keep their beacons lit, with no
// change to sim/. The checker's side of the same mutation is pinned in
// tests/model/facade_replay_test.cpp and the checker's mutation tests.
TEST(ProtocolScenario, ACoreMutationShowsUpInTheSimulation) {
  EXPECT_EQ(beacons_lit_at_finish(model::Mutation::None), 0);
  EXPECT_GT(beacons_lit_at_finish(model::Mutation::BeaconStaysOn), 0);
}

}  // namespace
}  // namespace morphcheck::sim
