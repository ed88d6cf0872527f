// A change to the protocol core shows up in both the checker and the
// simulation (issue 8): the same planted bug in model/ (BeaconStaysOn: the
// recruiter never switches its beacon off after the lock) makes the checker
// report a beacon-discipline violation on the abstract model, and makes the
// simulated recruiters keep their beacons lit in Box2D. Neither the checker
// nor sim/ is changed: both run the one core.
#include <gtest/gtest.h>

#include "../checker/check_fixture.hpp"
#include "morphcheck/sim/experiment.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

/// Organism robots whose beacons are lit when the shape is finished.
int simulated_beacons_at_finish(model::Mutation mutation) {
  sim::ExperimentConfig c;
  c.target = organisms::resolve_shape("BB00").tree;
  c.protocol.strategy = model::Strategy::MultipleEntries;
  c.protocol.mutation = mutation;
  c.robots = 8;
  c.seed = 7;
  c.def.arena_side_m = 3.0;
  c.time_limit_s = 3600.0;
  sim::Experiment e(c);
  int lit = -1;
  e.run([&](const sim::ExperimentEvent& ev) {
    if (ev.kind != sim::ExperimentEvent::Kind::ShapeFinished) return;
    lit = 0;
    for (sim::BodyId id = 0; id < static_cast<sim::BodyId>(c.robots); ++id) {
      if (e.controller(id).robot().in_organism() && e.world().beacons(id) != 0) ++lit;
    }
  });
  return lit;
}

TEST(CoreChange, BeaconStaysOnShowsUpInTheCheckerAndInTheSimulation) {
  const RunSpec clean{.shape = "BB00", .strategy = model::Strategy::MultipleEntries};
  RunSpec mutant = clean;
  mutant.mutation = model::Mutation::BeaconStaysOn;
  EXPECT_EQ(run_check(clean).verdict(PropertyId::BeaconDiscipline), checker::Verdict::Holds);
  EXPECT_EQ(run_check(mutant).verdict(PropertyId::BeaconDiscipline), checker::Verdict::Violated);
  EXPECT_EQ(simulated_beacons_at_finish(model::Mutation::None), 0);
  EXPECT_GT(simulated_beacons_at_finish(model::Mutation::BeaconStaysOn), 0);
}

}  // namespace
}  // namespace morphcheck::testing
