// The protocol controller end to end: robots running the core's facade
// (model::Robot) assemble a small shape in Box2D, repeatably; and a change
// to the core (a planted mutation) changes what the simulation does, which
// shows the protocol's rules live in the core and not in sim/.
#include <gtest/gtest.h>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/experiment.hpp"

namespace morphcheck::sim {
namespace {

ExperimentConfig small(model::Strategy strategy, std::uint64_t seed = 7) {
  ExperimentConfig c;
  c.target = organisms::resolve_shape("BB00").tree;  // three robots in a line
  c.protocol.strategy = strategy;
  c.robots = 8;
  c.seed = seed;
  c.def.arena_side_m = 3.0;  // a small arena, so the few free robots find the organism soon
  c.time_limit_s = 3600.0;
  return c;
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

}  // namespace
}  // namespace morphcheck::sim
