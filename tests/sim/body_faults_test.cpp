// The faults that strike bodies rather than messages: stalled wheels and a
// robot that dies.
#include <gtest/gtest.h>

#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

/// Drives straight, keeps its back beacon on and calls every step.
class Chatty final : public RobotController {
 public:
  ControlOutput control(const ControlInput&) override {
    ControlOutput out;
    out.wheels = WheelSpeeds{0.025, 0.025};
    out.beacons = bit(Face::back);
    out.messages.push_back({3, bit(Face::front)});
    out.state = "Flocking";
    return out;
  }
};

TEST(BodyFaults, AStalledRobotDoesNotMoveUntilTheStallEnds) {
  World world(default_sim_def(), 1);
  RuleFaults faults;
  faults.stalls.push_back({0, 0, 20});  // robot 0, steps [0, 20)
  world.set_fault_injector(&faults);
  const BodyId robot = world.add_robot(Pose{0.0, 0.0, 0.0}, std::make_unique<Chatty>());
  world.run_for(2.0);
  EXPECT_NEAR(world.pose(robot).x, 0.0, 1e-4);
  world.run_for(2.0);
  EXPECT_NEAR(world.pose(robot).x, 0.05, 0.005);  // 2 s at 2.5 cm/s
}

TEST(BodyFaults, ADeadRobotStopsSendsNothingAndItsBeaconsGoOut) {
  World world(default_sim_def(), 1);
  RuleFaults faults;
  faults.deaths.push_back({0, 10, 0});
  world.set_fault_injector(&faults);
  const BodyId robot = world.add_robot(Pose{0.0, 0.0, 0.0}, std::make_unique<Chatty>());
  const BodyId listener = world.add_robot(Pose{1.0, 0.0, 0.0});
  world.run_for(0.5);
  EXPECT_EQ(world.beacons(robot), bit(Face::back));
  EXPECT_FALSE(world.last_readings(listener).messages.empty());
  world.run_for(1.0);
  EXPECT_TRUE(world.dead(robot));
  EXPECT_EQ(world.state(robot), "Dead");
  EXPECT_EQ(world.beacons(robot), 0);
  EXPECT_TRUE(world.last_readings(listener).messages.empty());
  const double x = world.pose(robot).x;
  world.run_for(2.0);
  EXPECT_NEAR(world.pose(robot).x, x, 1e-3);
}

}  // namespace
}  // namespace morphcheck::sim
