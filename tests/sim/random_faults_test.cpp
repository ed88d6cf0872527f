// Faults at random rates: the rate is kept, the seed repeats the run.
#include <gtest/gtest.h>

#include "morphcheck/sim/random_faults.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

/// How many of n sends of `kind` a robot 1 m ahead hears.
int heard(RandomFaults& faults, MessageKind kind, int n) {
  World world(default_sim_def(), 1);
  world.set_fault_injector(&faults);
  const BodyId sender = world.add_robot(Pose{0.0, 0.0, 0.0});
  const BodyId receiver = world.add_robot(Pose{1.0, 0.0, 0.0});
  int count = 0;
  for (int i = 0; i < n; ++i) {
    world.send(sender, kind, bit(Face::front));
    world.step();
    count += static_cast<int>(world.last_readings(receiver).messages.size());
  }
  return count;
}

TEST(RandomFaults, LosesMessagesOfOneKindAtItsRate) {
  RandomFaults::Rates rates;
  rates.loss[2] = 0.3;
  RandomFaults faults(rates, 11);
  const int got = heard(faults, 2, 1000);
  EXPECT_NEAR(got, 700, 60);
  RandomFaults other_kind(rates, 11);
  EXPECT_EQ(heard(other_kind, 3, 100), 100);
  RandomFaults again(rates, 11);
  EXPECT_EQ(heard(again, 2, 1000), got);
}

TEST(RandomFaults, StallsLastTheirStepsAndDeathIsForEver) {
  RandomFaults::Rates rates;
  rates.stall_per_step = 1.0;
  rates.stall_steps = 5;
  RandomFaults faults(rates, 1);
  EXPECT_TRUE(faults.stalled(0, 0));
  EXPECT_TRUE(faults.stalled(0, 4));
  rates.stall_per_step = 0.0;
  RandomFaults none(rates, 1);
  EXPECT_FALSE(none.stalled(0, 0));

  RandomFaults::Rates deadly;
  deadly.death_per_step = 1.0;
  RandomFaults death(deadly, 1);
  World world(default_sim_def(), 1);
  world.set_fault_injector(&death);
  const BodyId robot = world.add_robot(Pose{});
  world.step();
  EXPECT_TRUE(world.dead(robot));
}

}  // namespace
}  // namespace morphcheck::sim
