// Docking: the weld at the exact pose, the lock's timing, undocking, and
// bodies that touch sitting flush (the polygon skin compensated).
#include <gtest/gtest.h>

#include <cmath>

#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distance(const Pose& a, const Pose& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Weld, JoinsTheNewcomersFrontToTheFaceAtTheExactPose) {
  World world(default_sim_def(), 1);
  const BodyId recruiter = world.add_robot(Pose{0.5, 0.5, 0.3});
  // Roughly in front of the recruiter's left face (which points at 0.3 + 90 degrees).
  const double n = 0.3 + kPi / 2;
  const BodyId newcomer =
      world.add_robot(Pose{0.5 + 0.085 * std::cos(n), 0.5 + 0.085 * std::sin(n), n + kPi + 0.05});
  ASSERT_TRUE(world.weld(recruiter, Face::left, newcomer));
  const Pose r = world.pose(recruiter);
  const Pose c = world.pose(newcomer);
  EXPECT_NEAR(distance(r, c), 0.08, 1e-5);
  EXPECT_NEAR(std::atan2(c.y - r.y, c.x - r.x), r.heading + kPi / 2, 1e-4);
  EXPECT_NEAR(std::remainder(c.heading - (r.heading + kPi / 2 + kPi), 2 * kPi), 0.0, 1e-4);
  EXPECT_EQ(world.link(recruiter, Face::left).latch, LatchState::closed);
  EXPECT_EQ(world.link(recruiter, Face::left).partner, newcomer);
  EXPECT_EQ(world.link(newcomer, Face::front).partner, recruiter);
  EXPECT_EQ(world.link(newcomer, Face::front).partner_face, Face::left);
  // A face takes one robot.
  const BodyId other = world.add_robot(Pose{-1.0, -1.0, 0.0});
  EXPECT_FALSE(world.weld(recruiter, Face::left, other));
}

TEST(Weld, HoldsThePoseWhileTheNewcomerDrivesAndTheRecruiterIsPushed) {
  World world(default_sim_def(), 1);
  const BodyId recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId newcomer = world.add_robot(Pose{-0.09, 0.0, 0.0});
  ASSERT_TRUE(world.weld(recruiter, Face::back, newcomer));
  const BodyId pusher = world.add_robot(Pose{0.2, 0.0, kPi});  // drives into the recruiter's front
  world.set_wheels(pusher, WheelSpeeds{0.025, 0.025});
  world.set_wheels(newcomer, WheelSpeeds{-0.02, 0.02});  // tries to turn away
  world.run_for(10.0);
  EXPECT_NEAR(distance(world.pose(recruiter), world.pose(newcomer)), 0.08, 0.001);
  EXPECT_NEAR(std::remainder(world.pose(newcomer).heading - world.pose(recruiter).heading, 2 * kPi), 0.0, 0.01);
}

TEST(Weld, UndockingOpensTheLock) {
  World world(default_sim_def(), 1);
  const BodyId recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId newcomer = world.add_robot(Pose{-0.08, 0.0, 0.0});
  ASSERT_TRUE(world.weld(recruiter, Face::back, newcomer));
  ASSERT_EQ(world.docked_pairs().size(), 1u);
  world.unweld(recruiter, Face::back);
  EXPECT_TRUE(world.docked_pairs().empty());
  EXPECT_EQ(world.link(recruiter, Face::back).latch, LatchState::open);
  EXPECT_EQ(world.link(newcomer, Face::front).latch, LatchState::open);
  // Free again: it can drive away.
  world.set_wheels(newcomer, WheelSpeeds{-0.025, -0.025});
  world.run_for(2.0);
  EXPECT_GT(distance(world.pose(recruiter), world.pose(newcomer)), 0.12);
}

// A controller that asks for one latch action on one face at one step.
class LatchAt final : public RobotController {
 public:
  LatchAt(std::uint64_t step, LatchRequest request) : step_(step), request_(request) {}
  ControlOutput control(const ControlInput& in) override {
    ControlOutput out;
    if (in.step == step_) out.latches.push_back(request_);
    return out;
  }

 private:
  std::uint64_t step_;
  LatchRequest request_;
};

TEST(Latch, ClosesAfterTheDockingStepsAndOpensAfterTheUndockingSteps) {
  const SimDef def = default_sim_def();
  World world(def, 1);
  const BodyId recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId newcomer = world.add_robot(Pose{-0.088, 0.003, 0.05});  // within tolerance
  ASSERT_TRUE(world.alignment(newcomer, recruiter, Face::back).within_tolerance);
  world.set_controller(recruiter, std::make_unique<LatchAt>(0, LatchRequest{Face::back, LatchRequest::Action::lock}));
  world.step();
  EXPECT_EQ(world.link(recruiter, Face::back).latch, LatchState::closing);
  for (int i = 1; i < def.docking_steps; ++i) world.step();
  EXPECT_EQ(world.link(recruiter, Face::back).latch, LatchState::closed);
  EXPECT_NEAR(distance(world.pose(recruiter), world.pose(newcomer)), 0.08, 1e-5);

  // The newcomer undocks (the paper's Disassembly is the child's action).
  const std::uint64_t at = world.steps();
  world.set_controller(newcomer, std::make_unique<LatchAt>(at, LatchRequest{Face::front, LatchRequest::Action::unlock}));
  world.step();
  EXPECT_EQ(world.link(newcomer, Face::front).latch, LatchState::opening);
  for (int i = 1; i < def.undocking_steps; ++i) world.step();
  EXPECT_EQ(world.link(newcomer, Face::front).latch, LatchState::open);
  EXPECT_EQ(world.link(recruiter, Face::back).latch, LatchState::open);
  EXPECT_TRUE(world.docked_pairs().empty());
}

TEST(Latch, AFailingLockDoesNotClose) {
  World world(default_sim_def(), 1);
  RuleFaults faults;
  const BodyId recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId newcomer = world.add_robot(Pose{-0.085, 0.0, 0.0});
  faults.failing_locks.push_back(recruiter);
  world.set_fault_injector(&faults);
  world.set_controller(recruiter, std::make_unique<LatchAt>(0, LatchRequest{Face::back, LatchRequest::Action::lock}));
  world.run_for(3.0);
  EXPECT_EQ(world.link(recruiter, Face::back).latch, LatchState::open);
  EXPECT_TRUE(world.docked_pairs().empty());
  (void)newcomer;
}

TEST(Touching, RobotsPressedTogetherSitFlush) {
  World world(default_sim_def(), 1);
  const BodyId still = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId pusher = world.add_robot(Pose{-0.12, 0.0, 0.0});
  world.set_wheels(pusher, WheelSpeeds{0.025, 0.025});
  world.run_for(5.0);  // 4 cm to close, then pushing
  EXPECT_NEAR(world.pose(still).x - world.pose(pusher).x, 0.08, 0.001);
  EXPECT_NEAR(world.pose(pusher).y, 0.0, 0.001);
}

TEST(Touching, ARobotPressedAgainstAWallStopsFlushWithIt) {
  World world(default_sim_def(), 1);
  const BodyId robot = world.add_robot(Pose{3.9, 0.0, 0.0});
  world.set_wheels(robot, WheelSpeeds{0.025, 0.025});
  world.run_for(4.0);
  EXPECT_NEAR(world.pose(robot).x, 4.0 - 0.04, 0.001);
}

}  // namespace
}  // namespace morphcheck::sim

namespace morphcheck::sim {
namespace {

TEST(Latch, ARobotDocksOntoTheSocketByLockingItsFront) {
  const SimDef def = default_sim_def();
  World world(def, 1);
  const BodyId socket = world.add_socket(Pose{0.0, 0.0, 0.0});
  // In front of the socket's front face (+x), facing it, 1 cm away.
  const BodyId seed = world.add_robot(Pose{0.09, 0.004, kPi + 0.03});
  world.set_controller(seed, std::make_unique<LatchAt>(0, LatchRequest{Face::front, LatchRequest::Action::lock}));
  world.run_for(def.control_period_s * def.docking_steps);
  ASSERT_EQ(world.link(socket, Face::front).latch, LatchState::closed);
  EXPECT_EQ(world.link(seed, Face::front).partner, socket);
  EXPECT_NEAR(world.pose(seed).x, 0.08, 1e-5);
  EXPECT_NEAR(world.pose(seed).y, 0.0, 1e-5);
}

}  // namespace
}  // namespace morphcheck::sim
