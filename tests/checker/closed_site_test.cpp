// A shape whose single-entry order closes a site: the robot meant for it can
// never reach it, and the check ends in a deadlock at that very site.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/model/label.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::testing {
namespace {

using checker::Verdict;
using properties::PropertyId;

TEST(ClosedSite, DeadlockTraceEndsAtTheSiteThePreAnalysisNames) {
  // RBRR0000: the last robot's approach cell is the power socket.
  const std::string sequence = "RBRR0000";
  const organisms::ShapeAnalysis a = organisms::analyse_shape(organisms::parse_sequence(sequence));
  ASSERT_TRUE(a.embeddable);
  ASSERT_FALSE(a.single_entry_open);
  ASSERT_TRUE(a.single_entry_closure);

  const CheckRun run = run_check({.shape = sequence, .strategy = kSingle});
  const auto& o = run.outcome(PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace);

  // In the last state the closed site's beacon is on, and the grid rule
  // says no robot can reach it.
  const model::AbstractModel& m = *run.model;
  model::Decoded last;
  m.decode(o.trace->states.back().data(), last);
  const std::uint64_t open = m.open_sites(last);
  const int site = m.site_of_node(a.single_entry_closure->child);
  ASSERT_GE(site, 0);
  EXPECT_TRUE(m.site(last, site).face.beacon);
  EXPECT_FALSE((open >> site) & 1u);
  // Recruiting into a wall also breaks beacon discipline.
  EXPECT_EQ(run.verdict(PropertyId::BeaconDiscipline), Verdict::Violated);
}

TEST(ClosedSite, ParallelDockingWallsInARobotThatIsAligning) {
  // BBLL0000L0: robot 4 docks on robot 3's left face, and robot 5 on the
  // seed's left face next to robot 4's approach. The single-entry order is
  // safe; multiple entries let robot 5 dock while robot 4 is aligning.
  const std::string sequence = "BBLL0000L0";
  const organisms::ShapeAnalysis a = organisms::analyse_shape(organisms::parse_sequence(sequence));
  ASSERT_TRUE(a.single_entry_open);
  ASSERT_FALSE(a.multiple_entries_open);
  EXPECT_TRUE(run_check({.shape = sequence, .strategy = kSingle}).all_hold());
  // One free robot cannot align at one face while another docks elsewhere.
  EXPECT_EQ(run_check({.shape = sequence, .strategy = kMultiple}).verdict(PropertyId::NoOverlap), Verdict::Holds);

  // In the permissive world, which has no bodies to block the way.
  const CheckRun run = run_check({.shape = sequence, .strategy = kMultiple, .free_robots = 2,
                                  .properties = properties::bit(PropertyId::NoOverlap), .world = kPermissive});
  const auto& o = run.outcome(PropertyId::NoOverlap);
  ASSERT_EQ(o.verdict, Verdict::Violated);
  ASSERT_TRUE(o.trace);
  EXPECT_TRUE(o.trace->ends_with_violating_step);
  EXPECT_EQ(o.trace->length(), 26u);
  const model::Label last = model::Label::unpack(o.trace->labels.back());
  EXPECT_EQ(last.kind, model::StepKind::Align);
  const model::Site& site = run.model->sites()[last.site];
  EXPECT_EQ(run.model->instance().target.display_name(site.recruiter), "3");
  EXPECT_EQ(site.side, organisms::Side::Left);
}

}  // namespace
}  // namespace morphcheck::testing
