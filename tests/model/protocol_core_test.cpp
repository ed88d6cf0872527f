// The protocol core's step functions, one rule at a time (Table 2 of the
// paper and the hardened variant's additions).

#include <gtest/gtest.h>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/newcomer.hpp"
#include "morphcheck/model/recruiter.hpp"
#include "morphcheck/model/strategy.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::model {
namespace {

const ProtocolDef kPaper{Strategy::MultipleEntries, Variant::Paper, Mutation::None};
const ProtocolDef kHardened{Strategy::MultipleEntries, Variant::Hardened, Mutation::None};

TEST(Newcomer, FollowsTableTwo) {
  Newcomer r;
  auto s = newcomer_step(kPaper, r, NewcomerEvent::HeardRecruitment);
  ASSERT_TRUE(s.handled);
  EXPECT_EQ(s.next.state, SwarmState::LocateBeacon);
  s = newcomer_step(kPaper, s.next, NewcomerEvent::BeaconSeen);
  EXPECT_EQ(s.next.state, SwarmState::Alignment);
  EXPECT_EQ(s.sent, Message::InRange);
  const auto expelled = newcomer_step(kPaper, s.next, NewcomerEvent::HeardExpelling);
  EXPECT_EQ(expelled.next.state, SwarmState::Flocking);
  s = newcomer_step(kPaper, s.next, NewcomerEvent::Aligned);
  EXPECT_EQ(s.next.state, SwarmState::Docking);
  EXPECT_EQ(s.sent, Message::DockingReady);
  s = newcomer_step(kPaper, s.next, NewcomerEvent::LockSensed);
  EXPECT_TRUE(s.joins_organism);
  EXPECT_FALSE(newcomer_step(kPaper, Newcomer{}, NewcomerEvent::Aligned).handled);
  EXPECT_FALSE(newcomer_step(kPaper, Newcomer{}, NewcomerEvent::Stalled).handled);
}

TEST(Newcomer, HardenedDocksOnlyOnItsGrant) {
  Newcomer aligning{SwarmState::Alignment};
  EXPECT_FALSE(newcomer_step(kHardened, aligning, NewcomerEvent::Aligned).handled);
  const auto granted = newcomer_step(kHardened, aligning, NewcomerEvent::Granted);
  ASSERT_TRUE(granted.next.granted);
  EXPECT_EQ(newcomer_step(kHardened, granted.next, NewcomerEvent::Aligned).next.state, SwarmState::Docking);
  const auto stalled = newcomer_step(kHardened, granted.next, NewcomerEvent::Stalled);
  EXPECT_EQ(stalled.sent, Message::Release);
  EXPECT_TRUE(stalled.next.releasing);
  EXPECT_FALSE(newcomer_step(kHardened, stalled.next, NewcomerEvent::Recovered).handled);
}

TEST(RecruitingFace, PausesOnInRangeAndResumesOnTheTimer) {
  Face f;
  auto s = face_step(kPaper, f, FaceEvent::Open);
  EXPECT_EQ(s.next, (Face{FaceStatus::Broadcasting, true}));
  s = face_step(kPaper, s.next, FaceEvent::InRangeReceived);
  EXPECT_EQ(s.next.status, FaceStatus::Paused);
  EXPECT_TRUE(s.next.beacon);
  EXPECT_EQ(face_step(kPaper, s.next, FaceEvent::TimerExpired).next.status, FaceStatus::Broadcasting);
  EXPECT_TRUE(face_step(kPaper, s.next, FaceEvent::DockingReadyReceived).try_lock);
  const auto locked = face_step(kPaper, s.next, FaceEvent::LockClosed);
  EXPECT_EQ(locked.next, (Face{FaceStatus::Filled, false}));
  EXPECT_TRUE(locked.robot_attached);
}

TEST(RecruitingFace, MutantLeavesTheBeaconOn) {
  const ProtocolDef mutant{Strategy::MultipleEntries, Variant::Paper, Mutation::BeaconStaysOn};
  EXPECT_TRUE(face_step(mutant, Face{FaceStatus::Paused, true}, FaceEvent::LockClosed).next.beacon);
}

TEST(Strategy, HandoverMatchesThePaper) {
  const std::string seq = "BBBLB00RB00000LB00RB00";
  EXPECT_EQ(handover(kPaper, seq, Side::Back), "BBLB00RB0000");
  EXPECT_EQ(handover(kPaper, seq, Side::Left), "B0");
  EXPECT_EQ(handover(kPaper, "LB00RB00", Side::Right), "B0");
  EXPECT_EQ(faces_to_open(seq).size(), 3u);
  EXPECT_TRUE(faces_to_open("").empty());
}

TEST(Strategy, SingleEntryTurnsFollowRecruitmentNodeList) {
  const organisms::Tree t = organisms::parse_sequence("BBBLB00RB00000LB00RB00");
  const SingleEntryPlan plan = SingleEntryPlan::of(t);
  const ProtocolDef single{Strategy::SingleEntry, Variant::Paper, Mutation::None};
  const SideList due = due_faces(single, plan, 0, 1);
  ASSERT_EQ(due.count, 1);
  EXPECT_EQ(due.side[0], Side::Back);
  EXPECT_TRUE(due_faces(single, plan, 0, 2).empty());
  EXPECT_EQ(id_from_info(single, plan, info_for_child(2)), 1);
  const ProtocolDef off{Strategy::SingleEntry, Variant::Paper, Mutation::IdOffByOne};
  EXPECT_EQ(id_from_info(off, plan, info_for_child(2)), 2);
}

TEST(Faults, ParseAndPrint) {
  EXPECT_EQ(to_string(parse_faults("none")), "none");
  EXPECT_EQ(to_string(parse_faults("ir-loss")), "ir-loss");
  EXPECT_EQ(to_string(parse_faults("stall, ir-loss:in-range")), "ir-loss:in-range,stall");
  EXPECT_THROW(parse_faults("ir-loss:smoke"), std::invalid_argument);
  try {
    parse_faults("ir-loss:smoke");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown message kind 'smoke' in fault 'ir-loss:smoke': expected one of in-range, "
                           "docking-ready, expelling, recruitment, grant, release");
  }
}

}  // namespace
}  // namespace morphcheck::model
