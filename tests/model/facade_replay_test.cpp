// The checker's counterexamples replayed through robot facades alone: each
// robot is a model::Robot fed exactly the core events the trace records for
// it, and must reach exactly the local states the trace records. This is
// what shows the abstract model holds no protocol rule of its own: every
// state a robot is in during the search is one its controller computes.

#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "../checker/check_fixture.hpp"
#include "morphcheck/model/robot.hpp"
#include "morphcheck/reports/trace_builder.hpp"

namespace morphcheck::testing {
namespace {

using properties::PropertyId;

/// Replays one trace; returns the number of core events fed.
int replay(const reports::Trace& trace, const std::shared_ptr<const model::Knowledge>& knowledge) {
  std::map<std::string, model::Robot> robots;
  const std::string seed = trace.config.node_names.front();
  robots.emplace(seed, model::Robot(knowledge));
  robots.at(seed).handle(model::RobotEvent::become_seed());
  int fed = 0;
  for (const reports::TraceStep& step : trace.steps) {
    SCOPED_TRACE("step " + std::to_string(step.index) + ": " + step.event);
    for (const reports::TraceInput& in : step.inputs) {
      auto it = robots.find(in.robot);
      if (it == robots.end()) it = robots.emplace(in.robot, model::Robot(knowledge)).first;  // a free robot arrives
      const auto event = model::event_from_words({in.event, in.face, in.in_position, in.count, in.sequence});
      EXPECT_TRUE(event.has_value()) << in.event;
      if (!event) continue;
      const model::RobotOutput out = it->second.handle(*event);
      EXPECT_TRUE(out.handled) << in.robot << " did not handle " << in.event;
      EXPECT_EQ(it->second.describe(), in.after) << in.robot << " after " << in.event;
      ++fed;
    }
    if (!step.becomes.empty()) {
      // The free robot that docked is from now on the robot at that node.
      auto it = robots.find(step.robot);
      EXPECT_NE(it, robots.end());
      if (it == robots.end()) continue;
      robots.insert_or_assign(step.becomes, it->second);
      robots.erase(it);
    }
  }
  return fed;
}

struct Instance {
  const char* shape;
  model::Strategy strategy;
  model::Variant variant;
  int k;
  const char* faults;
  model::WorldKind world;
  model::Mutation mutation = model::Mutation::None;
};

TEST(FacadeReplay, EveryPinnedCounterexampleReplaysThroughFacades) {
  const model::Variant paper = model::Variant::Paper;
  const model::Variant hardened = model::Variant::Hardened;
  const Instance cases[] = {
      {"organism2", kSingle, paper, 2, "none", kExclusive},
      {"organism2", kMultiple, paper, 2, "none", kPermissive},
      {"organism2", kSingle, paper, 2, "none", kPermissive},
      {"organism2", kMultiple, paper, 1, "crosstalk", kExclusive},
      {"organism2", kSingle, paper, 2, "ir-loss", kPermissive},
      {"B0", kSingle, paper, 1, "ir-loss:docking-ready", kExclusive},
      {"B0", kMultiple, paper, 1, "death", kExclusive},
      {"B0", kMultiple, paper, 1, "stall", kPermissive},
      {"BB00", kMultiple, paper, 1, "bus-loss", kExclusive},
      {"BB00L0", kSingle, paper, 1, "bus-loss", kExclusive},
      {"B0", kMultiple, paper, 1, "dock-fail", kExclusive},
      {"RBRR0000", kSingle, paper, 1, "none", kExclusive},
      {"B0", kMultiple, paper, 1, "none", kExclusive, model::Mutation::LockOnInRange},
      {"BB0L00", kMultiple, paper, 1, "none", kExclusive, model::Mutation::WrongBranch},
      {"BB0L00", kSingle, paper, 1, "none", kExclusive, model::Mutation::MissingTurnGuard},
      {"BB0L00", kMultiple, hardened, 2, "stall", kExclusive, model::Mutation::BeaconStaysOn},
      // Hardened single entry: its MSG-NewRobotAttached copies carry the count (the site closes after three dockings).
      {"RBRR0000", kSingle, hardened, 1, "none", kExclusive},
  };
  int traces = 0;
  int fed = 0;
  for (const Instance& c : cases) {
    SCOPED_TRACE(std::string(c.shape) + " " + std::string(model::to_string(c.strategy)) + " " + c.faults);
    const CheckRun run = run_check({.shape = c.shape, .strategy = c.strategy, .variant = c.variant, .mutation = c.mutation,
                                    .free_robots = c.k, .faults = c.faults, .world = c.world});
    const auto knowledge = model::Knowledge::of(run.model->protocol(), run.model->instance().target);
    for (const auto& o : run.result.outcomes) {
      if (!o.trace) continue;
      const auto property = static_cast<PropertyId>(o.property);
      const reports::Trace t = reports::build_trace(*run.system, *o.trace, property, c.shape);
      ++traces;
      fed += replay(t, knowledge);
    }
  }
  EXPECT_GE(traces, 20);
  EXPECT_GT(fed, 200);
}

TEST(FacadeReplay, AFacadeRunsTheWorkedRun) {
  // A worked run, B0, paper: the seed and f1, as the Box2D controller drives them.
  model::ProtocolDef def;
  const auto knowledge = model::Knowledge::of(def, organisms::resolve_shape("B0").tree);
  model::Robot seed(knowledge);
  model::Robot f1(knowledge);
  using model::NewcomerEvent;
  EXPECT_TRUE(seed.handle(model::RobotEvent::become_seed()).handled);
  model::OrganismInput decide;
  decide.event = model::OrganismEvent::Decide;
  EXPECT_EQ(seed.handle(model::RobotEvent::of(decide)).organism.opened.size(), 1u);
  EXPECT_EQ(seed.describe(), "Recruitment (back broadcasting; sequence 'B0')");
  EXPECT_TRUE(f1.handle(model::RobotEvent::of(NewcomerEvent::HeardRecruitment)).handled);
  EXPECT_EQ(f1.handle(model::RobotEvent::of(NewcomerEvent::BeaconSeen)).sent, model::Message::InRange);
  EXPECT_TRUE(f1.repeats().expelling);
  EXPECT_EQ(f1.handle(model::RobotEvent::of(NewcomerEvent::Aligned)).sent, model::Message::DockingReady);
  model::OrganismInput ready;
  ready.event = model::OrganismEvent::Face;
  ready.face_event = model::FaceEvent::DockingReadyReceived;
  EXPECT_TRUE(seed.handle(model::RobotEvent::of(ready)).organism.face.try_lock);
  ready.face_event = model::FaceEvent::LockClosed;
  const model::RobotOutput locked = seed.handle(model::RobotEvent::of(ready));
  ASSERT_TRUE(locked.organism.child_side.has_value());
  EXPECT_EQ(locked.organism.to_child.sequence, "");
  EXPECT_EQ(seed.describe(), "InOrganism (back filled; sequence 'B0')");
  EXPECT_TRUE(f1.handle(model::RobotEvent::of(NewcomerEvent::LockSensed)).joined);
  model::OrganismInput info;
  info.event = model::OrganismEvent::InfoReceived;
  EXPECT_TRUE(f1.handle(model::RobotEvent::of(info, "")).handled);
  EXPECT_EQ(f1.describe(), "InOrganism (sequence '')");
}

}  // namespace
}  // namespace morphcheck::testing
