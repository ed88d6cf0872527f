// The IR channel: range, the sender's LED cone, the receiver's channels as a
// bearing, occlusion, and the fault hook.
#include <gtest/gtest.h>

#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr MessageKind kHello = 7;

/// Sends one message from `sender`'s faces and returns what `receiver` heard.
std::vector<HeardMessage> heard(World& world, BodyId sender, FaceMask faces, BodyId receiver) {
  world.send(sender, kHello, faces);
  world.step();  // delivered, then read
  return world.last_readings(receiver).messages;
}

TEST(IrChannel, AMessageAheadIsHeardOnTheFacingChannelWithItsBearing) {
  World world(default_sim_def(), 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  // 1 m ahead of the sender, facing +y: the sender is on its left.
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, kPi / 2});
  const auto messages = heard(world, sender, bit(Face::front), receiver);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].message.kind, kHello);
  EXPECT_EQ(messages[0].message.sender, sender);
  EXPECT_EQ(messages[0].message.face, Face::front);
  EXPECT_EQ(messages[0].channels, bit(Face::left));
  EXPECT_NEAR(messages[0].bearing, kPi / 2, 1e-9);
}

TEST(IrChannel, ADiagonalSenderIsHeardOnTwoAdjacentChannels) {
  World world(default_sim_def(), 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  // Facing +x, the sender 45 degrees behind-left of it: back and left channels.
  const BodyId receiver = world.add_robot(Pose{0.7, -0.7, 0.0});
  const auto messages = heard(world, sender, bit(Face::front), receiver);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].channels, bit(Face::left) | bit(Face::back));
  EXPECT_NEAR(messages[0].bearing, 3 * kPi / 4, 1e-9);
}

TEST(IrChannel, NotHeardBeyond150cmOrOutsideTheLedCone) {
  World world(default_sim_def(), 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId far = world.add_robot(Pose{1.6, 0.0, 0.0});
  const BodyId behind = world.add_robot(Pose{-0.5, 0.0, 0.0});
  world.send(sender, kHello, bit(Face::front));
  world.step();
  EXPECT_TRUE(world.last_readings(far).messages.empty());
  EXPECT_TRUE(world.last_readings(behind).messages.empty());
}

TEST(IrChannel, ARobotInBetweenBlocksTheMessage) {
  World world(default_sim_def(), 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, 0.0});
  world.add_robot(Pose{0.5, 0.0, 0.0});
  EXPECT_TRUE(heard(world, sender, bit(Face::front), receiver).empty());
}

TEST(IrChannel, TheFaultHookDropsBySenderKindAndOccurrence) {
  World world(default_sim_def(), 1);
  RuleFaults faults;
  faults.drops.push_back({kHello, kNoBody, kNoBody, 0});  // only the first send
  world.set_fault_injector(&faults);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, 0.0});
  EXPECT_TRUE(heard(world, sender, bit(Face::front), receiver).empty());
  EXPECT_EQ(heard(world, sender, bit(Face::front), receiver).size(), 1u);
}

TEST(IrChannel, CrosstalkAddsTheNeighbouringChannels) {
  World world(default_sim_def(), 1);
  RuleFaults faults;
  faults.crosstalk_to_neighbours = true;
  world.set_fault_injector(&faults);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, kPi});  // facing the sender
  const auto messages = heard(world, sender, bit(Face::front), receiver);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].channels, bit(Face::front) | bit(Face::left) | bit(Face::right));
}

// The replay's hook (FaultInjector::hold): a delivery kept in the channel is
// heard later, as it arrived, even after the sender has moved away.
class HoldFor final : public FaultInjector {
 public:
  explicit HoldFor(int steps) : left_(steps) {}
  bool hold(const IrMessage&, BodyId) override { return left_-- > 0; }

 private:
  int left_;
};

TEST(IrChannel, AHeldDeliveryIsHeardLaterAsItArrived) {
  World world(default_sim_def(), 1);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, kPi / 2});
  HoldFor faults(3);   // asked at arrival, then once a step: held for three asks
  world.set_fault_injector(&faults);
  world.send(sender, kHello, bit(Face::front));
  world.step();
  EXPECT_TRUE(world.last_readings(receiver).messages.empty());
  world.set_wheels(sender, {0.05, -0.05});  // the sender turns away meanwhile
  world.step();
  EXPECT_TRUE(world.last_readings(receiver).messages.empty());
  world.step();
  EXPECT_TRUE(world.last_readings(receiver).messages.empty());
  world.step();
  const auto messages = world.last_readings(receiver).messages;
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].message.sender, sender);
  EXPECT_EQ(messages[0].channels, bit(Face::left));
  world.step();
  EXPECT_TRUE(world.last_readings(receiver).messages.empty());  // heard once
  world.set_fault_injector(nullptr);
}

}  // namespace
}  // namespace morphcheck::sim
