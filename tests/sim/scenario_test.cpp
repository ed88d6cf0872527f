// A small deterministic scenario end to end: a newcomer finds a recruiter by
// IR, aligns on its beacon, asks for the lock, and is welded at the exact
// docked pose; the same seed gives the same trajectory, bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "scripted_docking.hpp"

namespace morphcheck::sim {
namespace {

using scripted::DockingScene;

TEST(Scenario, ANewcomerDocksOntoTheRecruitersBackFace) {
  DockingScene scene(42);
  ASSERT_TRUE(scene.run(120.0)) << "newcomer state " << scene.world.state(scene.newcomer);
  const Pose r = scene.world.pose(scene.recruiter);
  const Pose n = scene.world.pose(scene.newcomer);
  EXPECT_NEAR(std::hypot(r.x - n.x, r.y - n.y), 0.08, 1e-4);
  EXPECT_NEAR(n.x, r.x - 0.08, 0.005);  // behind it: at its back face
  scene.world.run_for(1.0);
  EXPECT_EQ(scene.world.state(scene.newcomer), "InOrganism");
  EXPECT_EQ(scene.world.state(scene.recruiter), "InOrganism");
}

TEST(Scenario, TheSameSeedGivesTheSameTrajectory) {
  DockingScene a(42);
  DockingScene b(42);
  a.run(60.0);
  b.run(60.0);
  EXPECT_EQ(a.world.trajectory_hash(), b.world.trajectory_hash());
  EXPECT_EQ(a.world.steps(), b.world.steps());
}

TEST(Scenario, AnotherSeedGivesAnotherTrajectory) {
  DockingScene a(42);
  DockingScene b(43);
  a.run(60.0);
  b.run(60.0);
  EXPECT_NE(a.world.trajectory_hash(), b.world.trajectory_hash());
}

// Pinned for this toolchain (Debian 12: g++ 12.2, Box2D 2.4.1). A change
// here means the physics, the sensors or the skills changed: if that was
// meant, put the new value here and say so in the commit.
TEST(Scenario, TheTrajectoryHashIsPinned) {
  DockingScene scene(42);
  scene.run(60.0);
  EXPECT_EQ(scene.world.trajectory_hash(), 0x3b41662a7f53dfdeull) << std::hex << scene.world.trajectory_hash();
}

}  // namespace
}  // namespace morphcheck::sim
