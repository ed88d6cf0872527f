// MSG-NewRobotAttached under single entry: the paper's bare token, counted
// once per copy, and the hardened copy that carries the organism's count and
// is repeated on each bus link until the neighbour acknowledges it
// (docs/protocol-variants.md). A repeat must never be counted as a robot.

#include <gtest/gtest.h>

#include "morphcheck/model/robot.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::model {
namespace {

const ProtocolDef kPaperSingle{Strategy::SingleEntry, Variant::Paper, Mutation::None};
const ProtocolDef kHardenedSingle{Strategy::SingleEntry, Variant::Hardened, Mutation::None};

OrganismInput attached(int count, bool from_parent = false, Side side = Side::Back) {
  OrganismInput in;
  in.event = OrganismEvent::NewRobotAttached;
  in.from_parent = from_parent;
  in.side = side;
  in.attached_count = count;
  return in;
}

OrganismRobot counting(int count) {
  OrganismRobot r;
  r.informed = true;
  r.count = count;
  return r;
}

TEST(NewRobotAttached, PaperCountsEveryCopy) {
  const SingleEntryPlan plan;
  OrganismStep s = organism_step(kPaperSingle, plan, counting(2), attached(0));
  ASSERT_TRUE(s.handled);
  EXPECT_EQ(s.next.count, 3);
  EXPECT_TRUE(s.propagate);
  EXPECT_EQ(s.attached_count, 0);  // a bare token
  // The same copy again is one robot more: why the paper cannot repeat it.
  s = organism_step(kPaperSingle, plan, s.next, attached(0));
  EXPECT_EQ(s.next.count, 4);
}

TEST(NewRobotAttached, HardenedTakesTheCarriedCountOnce) {
  const SingleEntryPlan plan;
  const OrganismStep news = organism_step(kHardenedSingle, plan, counting(2), attached(3));
  ASSERT_TRUE(news.handled);
  EXPECT_EQ(news.next.count, 3);
  EXPECT_TRUE(news.propagate);
  EXPECT_EQ(news.attached_count, 3);
  // A repeat, and a copy older than what the robot knows: heard, not counted, not passed on.
  for (int stale : {3, 2}) {
    const OrganismStep repeat = organism_step(kHardenedSingle, plan, news.next, attached(stale));
    EXPECT_TRUE(repeat.handled) << stale;
    EXPECT_EQ(repeat.next.count, 3) << stale;
    EXPECT_FALSE(repeat.propagate) << stale;
  }
  // A copy that skips a count (an earlier one still on its way) is news too.
  EXPECT_EQ(organism_step(kHardenedSingle, plan, news.next, attached(5)).next.count, 5);
  // A hardened copy always carries a count.
  EXPECT_FALSE(organism_step(kHardenedSingle, plan, counting(2), attached(0)).handled);
}

TEST(NewRobotAttached, HardenedInfoOvertakenByANewerCountKeepsTheNewer) {
  const auto tree = organisms::parse_sequence("BBB000");
  const auto k = Knowledge::of(kHardenedSingle, {tree});
  OrganismRobot r = newly_docked_robot();
  r = organism_step(kHardenedSingle, k->plan, r, attached(4, true)).next;
  OrganismInput info;
  info.event = OrganismEvent::InfoReceived;
  info.handover.info.count = 3;
  const OrganismStep s = organism_step(kHardenedSingle, k->plan, r, info);
  ASSERT_TRUE(s.handled);
  EXPECT_EQ(s.next.count, 4);
  EXPECT_EQ(s.next.id, k->plan.sorted[2]);  // its identity is the handover's
}

/// Drives `recruiter`'s back face through a lock with `child` (both facades),
/// the child taking its organism information; returns the lock's output.
RobotOutput lock_child_on_back(Robot& recruiter, Robot& child) {
  OrganismInput in;
  in.event = OrganismEvent::Face;
  in.side = Side::Back;
  in.face_event = FaceEvent::InRangeReceived;
  recruiter.handle(RobotEvent::of(in));
  in.face_event = FaceEvent::DockingReadyReceived;
  in.face_input.from_grantee = true;
  recruiter.handle(RobotEvent::of(in));
  in.face_event = FaceEvent::LockClosed;
  const RobotOutput closed = recruiter.handle(RobotEvent::of(in));
  for (NewcomerEvent e : {NewcomerEvent::HeardRecruitment, NewcomerEvent::BeaconSeen, NewcomerEvent::Granted,
                          NewcomerEvent::Aligned, NewcomerEvent::LockSensed}) {
    child.handle(RobotEvent::of(e));
  }
  OrganismInput info;
  info.event = OrganismEvent::InfoReceived;
  info.handover.info = closed.organism.to_child.info;
  child.handle(RobotEvent::of(info));
  child.handle(RobotEvent::of(OrganismInput{}));  // Decide: its turn may come
  return closed;
}

// A chain seed - a - b (BB00... grown on back faces): a's lock on b tells the
// seed over a's front link; hardened repeats that until the seed acknowledges.
TEST(NewRobotAttached, HardenedFacadeRepeatsOnEachLinkUntilAcknowledged) {
  const auto tree = organisms::parse_sequence("BBB000");
  for (const ProtocolDef& def : {kPaperSingle, kHardenedSingle}) {
    SCOPED_TRACE(std::string(to_string(def.variant)));
    const bool hardened = def.variant == Variant::Hardened;
    const auto k = Knowledge::of(def, {tree});
    Robot seed(k), a(k), b(k);
    seed.handle(RobotEvent::become_seed());
    seed.handle(RobotEvent::of(OrganismInput{}));
    lock_child_on_back(seed, a);
    // The seed's own lock tells nobody: its only link is to the new child.
    for (int link = 0; link < kBusLinks; ++link) EXPECT_EQ(seed.repeated_attached(link), 0) << link;
    ASSERT_EQ(a.organism().count, 2);
    const RobotOutput closed = lock_child_on_back(a, b);
    ASSERT_TRUE(closed.organism.propagate);
    EXPECT_EQ(closed.organism.attached_count, hardened ? 3 : 0);
    EXPECT_EQ(a.repeated_attached(kFrontLink), hardened ? 3 : 0);
    EXPECT_EQ(a.repeated_attached(bus_link(false, Side::Back)), 0);  // b is handed its info instead

    const RobotOutput heard = seed.handle(RobotEvent::of(attached(closed.organism.attached_count, false, Side::Back)));
    EXPECT_TRUE(heard.handled);
    EXPECT_EQ(heard.ack_attached, hardened);
    EXPECT_EQ(seed.organism().count, 3);
    // The seed passes it on to no one: it came in on the seed's only child link.
    for (int link = 0; link < kBusLinks; ++link) EXPECT_EQ(seed.repeated_attached(link), 0) << link;
    // The repeat a sends before the acknowledgement reaches it.
    const RobotOutput again = seed.handle(RobotEvent::of(attached(closed.organism.attached_count, false, Side::Back)));
    EXPECT_EQ(seed.organism().count, hardened ? 3 : 4);
    EXPECT_EQ(again.ack_attached, hardened);
    if (!hardened) continue;
    // An acknowledgement of an older count does not end the repeats; the right one does, once.
    EXPECT_FALSE(a.handle(RobotEvent::attached_acked(kFrontLink, 2)).handled);
    EXPECT_EQ(a.repeated_attached(kFrontLink), 3);
    EXPECT_TRUE(a.handle(RobotEvent::attached_acked(kFrontLink, 3)).handled);
    EXPECT_EQ(a.repeated_attached(kFrontLink), 0);
    EXPECT_FALSE(a.handle(RobotEvent::attached_acked(kFrontLink, 3)).handled);
  }
}

TEST(NewRobotAttached, TraceWordsCarryTheCountBothWays) {
  const RobotEvent e = RobotEvent::of(attached(4, true));
  const EventWords w = words_of(e);
  EXPECT_EQ(w.name, "new-robot-attached");
  EXPECT_EQ(w.face, "front");
  ASSERT_TRUE(w.count.has_value());
  EXPECT_EQ(*w.count, 4);
  const auto back = event_from_words(w);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->organism.attached_count, 4);
  EXPECT_TRUE(back->organism.from_parent);

  const EventWords ack = words_of(RobotEvent::attached_acked(bus_link(false, Side::Left), 5));
  EXPECT_EQ(ack.name, "new-robot-attached-acked");
  EXPECT_EQ(ack.face, "left");
  const auto ack_back = event_from_words(ack);
  ASSERT_TRUE(ack_back.has_value());
  EXPECT_EQ(ack_back->acked_link, bus_link(false, Side::Left));
  EXPECT_EQ(ack_back->acked_count, 5);
  EXPECT_FALSE(event_from_words({"new-robot-attached-acked", "left", true, std::nullopt, std::nullopt}).has_value());
}

}  // namespace
}  // namespace morphcheck::model
