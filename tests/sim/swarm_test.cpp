// A wandering swarm keeps the world's physical laws: nobody leaves the arena,
// no two robots overlap (two squares that do not overlap have their inscribed
// circles apart, so centres at least one side apart), and the run repeats.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "morphcheck/sim/noise.hpp"
#include "morphcheck/sim/wanderer.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

/// 40 robots on a 30 cm lattice in the middle of the arena (crowded on
/// purpose), random headings.
void populate(World& world) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 40; ++i) {
    Wanderer::Options options;
    options.message = 1;
    options.message_period = 10;
    world.add_robot(Pose{0.3 * (i % 8) - 1.05, 0.3 * (i / 8) - 0.6, uniform(rng, -3.14, 3.14)},
                    std::make_unique<Wanderer>(options));
  }
}

TEST(Swarm, WanderingRobotsStayInTheArenaAndNeverOverlap) {
  World world(default_sim_def(), 5);
  populate(world);
  const double limit = 4.0 - 0.04 + 0.001;
  double closest = 1.0;
  for (int step = 0; step < 3000; ++step) {  // 5 minutes
    world.step();
    for (BodyId a = 0; a < world.body_count(); ++a) {
      const Pose p = world.pose(a);
      ASSERT_LT(std::abs(p.x), limit) << "robot " << a << " at step " << step;
      ASSERT_LT(std::abs(p.y), limit) << "robot " << a << " at step " << step;
      for (BodyId b = a + 1; b < world.body_count(); ++b) {
        const Pose q = world.pose(b);
        closest = std::min(closest, std::hypot(p.x - q.x, p.y - q.y));
      }
    }
  }
  EXPECT_GT(closest, 0.08 - 0.001);
  // The swarm spreads out: the robots are no longer on their lattice.
  double spread = 0.0;
  for (BodyId a = 0; a < world.body_count(); ++a) spread = std::max(spread, std::abs(world.pose(a).x));
  EXPECT_GT(spread, 1.5);
}

TEST(Swarm, TheSameSeedGivesTheSameSwarm) {
  World a(default_sim_def(), 5);
  World b(default_sim_def(), 5);
  populate(a);
  populate(b);
  a.run_for(60.0);
  b.run_for(60.0);
  EXPECT_EQ(a.trajectory_hash(), b.trajectory_hash());
}

}  // namespace
}  // namespace morphcheck::sim
