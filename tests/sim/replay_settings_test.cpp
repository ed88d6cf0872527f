// What the replay derives from the simulation's parameters (sim/replay.hpp):
// the deadlock window, from the variant's timers, the controller's own and
// a margin for the slowest physical step; and the longest the channel may
// hold a delivery, IR's latency of one control period.
#include <gtest/gtest.h>

#include "morphcheck/sim/replay.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

const model::ProtocolDef kPaper{model::Strategy::SingleEntry, model::Variant::Paper, model::Mutation::None};
const model::ProtocolDef kHardened{model::Strategy::SingleEntry, model::Variant::Hardened, model::Mutation::None};

// The margin: aligning across the beacon's 25 cm at 1.9 cm/s, a lock (20
// steps) and two MSG-Recruitment periods (2 x 10 steps), at 0.1 s a step.
constexpr double kMargin = 0.25 / 0.019 + (20 + 2 * 10) * 0.1;

TEST(ReplaySettings, TheDeadlockWindowIsTheLongestTimerPlusTheMargin) {
  const SimDef def = default_sim_def();
  const model::FaceTimerSteps timers;   // T_i 150 steps, T_g 300
  // Paper: T_i (15 s) is the longest, with the give-up (10 s) or without it.
  EXPECT_NEAR(deadlock_window_s(def, kPaper, timers, true), 15.0 + kMargin, 1e-9);
  EXPECT_NEAR(deadlock_window_s(def, kPaper, timers, false), 15.0 + kMargin, 1e-9);
  // Hardened: T_g (30 s).
  EXPECT_NEAR(deadlock_window_s(def, kHardened, timers, true), 30.0 + kMargin, 1e-9);
}

TEST(ReplaySettings, TheWindowFollowsEachTimerThatIsTheLongest) {
  SimDef def = default_sim_def();
  model::FaceTimerSteps timers;
  timers.inrange_silence = 400;   // T_i 40 s
  EXPECT_NEAR(deadlock_window_s(def, kPaper, timers, true), 40.0 + kMargin, 1e-9);
  // A slow lock (4 s): the give-up, five docking times (20 s), is the longest
  // timer when it is on; the margin takes the slower lock too.
  timers = model::FaceTimerSteps{};
  def.docking_steps = 40;
  const double margin = 0.25 / 0.019 + (40 + 2 * 10) * 0.1;
  EXPECT_NEAR(deadlock_window_s(def, kPaper, timers, true), 20.0 + margin, 1e-9);
  EXPECT_NEAR(deadlock_window_s(def, kPaper, timers, false), 15.0 + margin, 1e-9);
}

TEST(ReplaySettings, TheLongestHoldIsTheChannelsOwnLatency) {
  const SimDef def = default_sim_def();
  EXPECT_EQ(ir_latency_steps(def), 1);
  // The channel: sent in one control step, heard at the next.
  World world(def, 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{0.5, 0.0, 3.14159265358979323846});
  world.send(sender, 7, bit(Face::front));
  world.step();
  ASSERT_EQ(world.last_readings(receiver).messages.size(), 1u);
}

TEST(ReplaySettings, PlacementsAreASmallDeterministicSet) {
  EXPECT_EQ(replay_placement(0).lead_steps, 0);
  EXPECT_DOUBLE_EQ(replay_placement(0).distance_factor, 1.0);
  EXPECT_DOUBLE_EQ(replay_placement(1).distance_factor, 0.625);
  EXPECT_EQ(replay_placement(2).lead_steps, 1);
  EXPECT_TRUE(replay_placement(2).mirrored);
  EXPECT_EQ(describe(replay_placement(1)), "placement 1: 10 cm in front of its face, switched on when its first step is next");
  EXPECT_EQ(describe(replay_placement(2)),
            "placement 2: 16 cm in front of its face, competitors on the other side first, switched on 1 trace step(s) "
            "before its first");
}

}  // namespace
}  // namespace morphcheck::sim
