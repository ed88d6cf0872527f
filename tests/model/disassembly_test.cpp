// The disassembly rules of the protocol core (table 2, #5 and #6), one rule
// at a time, and the same rules through the robot facade: a three-robot
// organism taken apart leaves first by MSG-UnDocked alone, and a new shape
// chosen for the next cycle handed down with the organism information.

#include <gtest/gtest.h>

#include "morphcheck/model/disassembly.hpp"
#include "morphcheck/model/robot.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::model {
namespace {

const ProtocolDef kPaper{Strategy::MultipleEntries, Variant::Paper, Mutation::None};
const ProtocolDef kHardened{Strategy::MultipleEntries, Variant::Hardened, Mutation::None};
const ProtocolDef kSingle{Strategy::SingleEntry, Variant::Paper, Mutation::None};

OrganismRobot with_children(std::initializer_list<Side> sides) {
  OrganismRobot r;
  r.informed = true;
  for (Side s : sides) r.face(s) = Face{FaceStatus::Filled, false};
  return r;
}

DisassemblyInput undocked(Side s, bool from_child = false) {
  return {DisassemblyEvent::UnDockedReceived, s, from_child};
}

TEST(Disassembly, ALeafUndocksAtOnce) {
  const DisassemblyStep s = begin_disassembly(kPaper, with_children({}));
  ASSERT_TRUE(s.handled);
  EXPECT_EQ(s.next.phase, DisassemblyPhase::Unlocking);
  EXPECT_TRUE(s.unlock_front);
  EXPECT_EQ(s.sent, Message::None);  // MSG-UnDocked only once it is clear
}

TEST(Disassembly, ARobotWithChildrenWaitsForEachMsgUnDocked) {
  DisassemblyStep s = begin_disassembly(kPaper, with_children({Side::Back, Side::Left}));
  EXPECT_EQ(s.next.phase, DisassemblyPhase::Waiting);
  EXPECT_FALSE(s.unlock_front);
  EXPECT_TRUE(s.next.child_on(Side::Back));
  EXPECT_TRUE(s.next.child_on(Side::Left));
  EXPECT_FALSE(s.next.child_on(Side::Right));
  // A face that holds no child ignores MSG-UnDocked.
  EXPECT_FALSE(disassembly_step(kPaper, s.next, undocked(Side::Right)).handled);
  s = disassembly_step(kPaper, s.next, undocked(Side::Back));
  ASSERT_TRUE(s.handled);
  EXPECT_FALSE(s.unlock_front);  // the left child is still docked
  EXPECT_EQ(s.next.phase, DisassemblyPhase::Waiting);
  s = disassembly_step(kPaper, s.next, undocked(Side::Left));
  EXPECT_TRUE(s.unlock_front);
  EXPECT_EQ(s.next.phase, DisassemblyPhase::Unlocking);
}

TEST(Disassembly, UnlockBackOffThenMsgUnDockedAndFlocking) {
  DisassemblyStep s = begin_disassembly(kPaper, with_children({}));
  EXPECT_FALSE(disassembly_step(kPaper, s.next, {DisassemblyEvent::BackedOff}).handled);  // not unlocked yet
  s = disassembly_step(kPaper, s.next, {DisassemblyEvent::FrontUnlocked});
  ASSERT_TRUE(s.handled);
  EXPECT_TRUE(s.back_off);
  EXPECT_EQ(s.next.phase, DisassemblyPhase::BackingOff);
  EXPECT_FALSE(s.leaves_organism);
  s = disassembly_step(kPaper, s.next, {DisassemblyEvent::BackedOff});
  ASSERT_TRUE(s.handled);
  EXPECT_EQ(s.sent, Message::UnDocked);
  EXPECT_TRUE(s.leaves_organism);
}

TEST(Disassembly, PaperTakesAnyMsgUnDockedHardenedOnlyItsChilds) {
  const Disassembling waiting = begin_disassembly(kPaper, with_children({Side::Back})).next;
  EXPECT_TRUE(disassembly_step(kPaper, waiting, undocked(Side::Back, false)).unlock_front);
  EXPECT_FALSE(disassembly_step(kHardened, waiting, undocked(Side::Back, false)).handled);
  EXPECT_TRUE(disassembly_step(kHardened, waiting, undocked(Side::Back, true)).unlock_front);
}

TEST(Disassembly, HardenedFreesAFaceWhoseChildLeftSilently) {
  const Disassembling waiting = begin_disassembly(kHardened, with_children({Side::Right})).next;
  const DisassemblyInput lost{DisassemblyEvent::ChildLinkLost, Side::Right};
  // The paper's robot waits for ever for a lost MSG-UnDocked.
  EXPECT_FALSE(disassembly_step(kPaper, waiting, lost).handled);
  const DisassemblyStep s = disassembly_step(kHardened, waiting, lost);
  ASSERT_TRUE(s.handled);
  EXPECT_TRUE(s.unlock_front);
}

TEST(Disassembly, RecruitingFacesStop) {
  OrganismRobot r = with_children({Side::Back});
  r.face(Side::Left) = Face{FaceStatus::Broadcasting, true};
  r.face(Side::Right) = Face{FaceStatus::Filled, true};  // a beacon left on (BeaconStaysOn)
  const OrganismRobot stopped = stop_recruiting(r);
  EXPECT_EQ(stopped.face(Side::Left), Face{});
  EXPECT_EQ(stopped.face(Side::Back), (Face{FaceStatus::Filled, false}));
  EXPECT_FALSE(stopped.face(Side::Right).beacon);
  EXPECT_EQ(stopped.state(), OrganismState::InOrganism);
}

TEST(Disassembly, EveryEventHasAMachineName) {
  for (int i = 0; i < kDisassemblyEvents; ++i) {
    const auto e = static_cast<DisassemblyEvent>(i);
    EXPECT_NE(event_name(e), "?");
    EventWords w = words_of(RobotEvent::of(DisassemblyInput{e, Side::Left, true}));
    const auto back = event_from_words(w);
    ASSERT_TRUE(back.has_value()) << w.name;
    EXPECT_EQ(back->type, RobotEvent::Type::Disassembly);
    EXPECT_EQ(back->disassembly.event, e);
  }
}

// --- through the facade -------------------------------------------------------

/// A seed S with one child C on its back, itself with a child G on its back:
/// the chain BB00, assembled by the facade's own events.
struct Chain {
  std::shared_ptr<const Knowledge> k;
  Robot seed, child, grandchild;
  explicit Chain(const ProtocolDef& def, std::vector<organisms::Tree> shapes, int shape)
      : k(Knowledge::of(def, shapes)), seed(k), child(k), grandchild(k) {
    EXPECT_TRUE(seed.handle(RobotEvent::become_seed(shape)).handled);
    dock(seed, child);
    dock(child, grandchild);
  }
  /// The newcomer docks on the recruiter's back face and is handed its info.
  static void dock(Robot& recruiter, Robot& newcomer) {
    OrganismInput decide;
    recruiter.handle(RobotEvent::of(decide));
    ASSERT_EQ(recruiter.organism().face(Side::Back).status, FaceStatus::Broadcasting);
    for (NewcomerEvent e : {NewcomerEvent::HeardRecruitment, NewcomerEvent::BeaconSeen, NewcomerEvent::Aligned}) {
      ASSERT_TRUE(newcomer.handle(RobotEvent::of(e)).handled);
    }
    OrganismInput lock;
    lock.event = OrganismEvent::Face;
    lock.side = Side::Back;
    lock.face_event = FaceEvent::DockingReadyReceived;
    ASSERT_TRUE(recruiter.handle(RobotEvent::of(lock)).organism.face.try_lock);
    lock.face_event = FaceEvent::LockClosed;
    const RobotOutput closed = recruiter.handle(RobotEvent::of(lock));
    ASSERT_TRUE(closed.organism.child_side.has_value());
    ASSERT_TRUE(newcomer.handle(RobotEvent::of(NewcomerEvent::LockSensed)).joined);
    OrganismInput info;
    info.event = OrganismEvent::InfoReceived;
    info.handover.info = closed.organism.to_child.info;
    ASSERT_TRUE(newcomer.handle(RobotEvent::of(info, std::string(closed.organism.to_child.sequence))).handled);
  }
};

RobotOutput order(Robot& r) { return r.handle(RobotEvent::of(DisassemblyInput{DisassemblyEvent::Required})); }

/// Unlock, back off, leave: what the robot sends when it goes.
Message leave(Robot& r) {
  EXPECT_TRUE(r.handle(RobotEvent::of(DisassemblyInput{DisassemblyEvent::FrontUnlocked})).disassembly.back_off);
  const RobotOutput o = r.handle(RobotEvent::of(DisassemblyInput{DisassemblyEvent::BackedOff}));
  EXPECT_TRUE(o.disassembly.leaves_organism);
  return o.disassembly.sent;
}

TEST(DisassemblyFacade, TheChainComesApartLeavesFirstByMsgUnDocked) {
  Chain c(kPaper, {organisms::parse_sequence("BB00")}, 0);
  EXPECT_FALSE(order(c.seed).disassembly.unlock_front);
  EXPECT_FALSE(order(c.child).disassembly.unlock_front);
  EXPECT_TRUE(order(c.grandchild).disassembly.unlock_front);  // the leaf
  EXPECT_TRUE(c.seed.disassembling());
  EXPECT_EQ(c.child.describe(), "Disassembly (waiting for back)");
  // A disassembling robot recruits no more.
  EXPECT_FALSE(c.child.handle(RobotEvent::of(OrganismInput{})).handled);
  EXPECT_EQ(leave(c.grandchild), Message::UnDocked);
  EXPECT_FALSE(c.grandchild.in_organism());
  EXPECT_EQ(c.grandchild.swarm().state, SwarmState::Flocking);
  // Its MSG-UnDocked reaches the child's back face: the child is a leaf now.
  EXPECT_TRUE(c.child.handle(RobotEvent::of(undocked(Side::Back))).disassembly.unlock_front);
  EXPECT_EQ(leave(c.child), Message::UnDocked);
  EXPECT_TRUE(c.seed.handle(RobotEvent::of(undocked(Side::Back))).disassembly.unlock_front);
  EXPECT_EQ(leave(c.seed), Message::UnDocked);
  EXPECT_FALSE(c.seed.in_organism());
  EXPECT_EQ(c.seed.describe(), "Flocking");
}

TEST(DisassemblyFacade, AFreeRobotHasNothingToDisassemble) {
  Robot r(Knowledge::of(kPaper, organisms::parse_sequence("B0")));
  EXPECT_FALSE(order(r).handled);
  EXPECT_FALSE(r.handle(RobotEvent::of(undocked(Side::Back))).handled);
}

// The seed's choice of shape travels with the organism information, so a
// robot docking in the next cycle grows the new shape (single entry: its ID
// comes from that shape's node lists).
TEST(DisassemblyFacade, TheNextCycleGrowsTheShapeTheSeedChose) {
  const std::vector<organisms::Tree> shapes = {organisms::parse_sequence("B0L0R0"), organisms::parse_sequence("BB00")};
  for (const ProtocolDef& def : {kPaper, kSingle}) {
    Chain c(def, shapes, 1);
    EXPECT_EQ(c.seed.shape(), 1);
    EXPECT_EQ(c.child.shape(), 1);
    EXPECT_EQ(c.grandchild.shape(), 1);
    EXPECT_TRUE(c.grandchild.organism().informed);
    // A robot handed an organism index it does not know is not informed.
    Robot stray(c.k);
    stray.handle(RobotEvent::become_seed(7));
    EXPECT_FALSE(stray.in_organism());
  }
}

// Hardened repeats the organism information until the child acknowledges
// it (docs/protocol-variants.md, "Retransmission"); the paper sends it once.
TEST(OrganismRepeats, HardenedRepeatsTheHandoverUntilAcknowledged) {
  const auto tree = organisms::parse_sequence("B0");
  for (const ProtocolDef& def : {kPaper, kHardened}) {
    const bool hardened = def.variant == Variant::Hardened;
    const auto k = Knowledge::of(def, {tree});
    Robot seed(k), child(k);
    seed.handle(RobotEvent::become_seed());
    seed.handle(RobotEvent::of(OrganismInput{}));
    OrganismInput in;
    in.event = OrganismEvent::Face;
    in.side = Side::Back;
    in.face_event = FaceEvent::InRangeReceived;
    seed.handle(RobotEvent::of(in));
    in.face_event = FaceEvent::DockingReadyReceived;
    in.face_input.from_grantee = true;
    seed.handle(RobotEvent::of(in));
    in.face_event = FaceEvent::LockClosed;
    const RobotOutput closed = seed.handle(RobotEvent::of(in));
    ASSERT_TRUE(closed.organism.child_side.has_value()) << to_string(def.variant);
    EXPECT_EQ(seed.repeated_handover(Side::Back).has_value(), hardened);
    child.handle(RobotEvent::of(NewcomerEvent::HeardRecruitment));
    child.handle(RobotEvent::of(NewcomerEvent::BeaconSeen));
    child.handle(RobotEvent::of(NewcomerEvent::Granted));
    child.handle(RobotEvent::of(NewcomerEvent::Aligned));
    ASSERT_TRUE(child.handle(RobotEvent::of(NewcomerEvent::LockSensed)).joined);
    OrganismInput info;
    info.event = OrganismEvent::InfoReceived;
    info.handover.info = closed.organism.to_child.info;
    const std::string seq(closed.organism.to_child.sequence);
    EXPECT_EQ(child.handle(RobotEvent::of(info, seq)).ack_info, hardened);
    // A repeat that arrives after the first copy is acknowledged again, and changes nothing.
    const RobotOutput again = child.handle(RobotEvent::of(info, seq));
    EXPECT_EQ(again.ack_info, hardened);
    EXPECT_TRUE(child.organism().informed);
    EXPECT_EQ(seed.handle(RobotEvent::info_acked(Side::Back)).handled, hardened);
    EXPECT_FALSE(seed.repeated_handover(Side::Back).has_value());
    EXPECT_FALSE(seed.handle(RobotEvent::info_acked(Side::Back)).handled);
  }
}

// The face timers are the core's: the facade starts T_i when a face pauses,
// restarts it on the next MSG-InRange, and fires TimerExpired when it runs out.
TEST(FaceTimers, TheFacadeRunsTiAsTheCoreSays) {
  FaceTimerSteps steps;
  steps.inrange_silence = 3;
  const auto k = Knowledge::of(kPaper, {organisms::parse_sequence("B0")}, steps);
  Robot seed(k);
  seed.handle(RobotEvent::become_seed());
  seed.handle(RobotEvent::of(OrganismInput{}));
  OrganismInput heard;
  heard.event = OrganismEvent::Face;
  heard.side = Side::Back;
  heard.face_event = FaceEvent::InRangeReceived;
  seed.handle(RobotEvent::of(heard));
  EXPECT_EQ(seed.timer_left(Side::Back), 3);
  EXPECT_TRUE(seed.tick().empty());
  seed.handle(RobotEvent::of(heard));  // (re)start T_i, Algorithm 2 lines 15-17
  EXPECT_EQ(seed.timer_left(Side::Back), 3);
  EXPECT_TRUE(seed.tick().empty());
  EXPECT_TRUE(seed.tick().empty());
  const std::vector<RobotEvent> due = seed.tick();
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].organism.face_event, FaceEvent::TimerExpired);
  seed.handle(due[0]);
  EXPECT_EQ(seed.organism().face(Side::Back).status, FaceStatus::Broadcasting);
  EXPECT_EQ(seed.timer_left(Side::Back), 0);
}

TEST(FaceTimers, HardenedTgCountsTheGranteesSilence) {
  EXPECT_EQ(face_timer(kHardened, Face{FaceStatus::Reserved, true}), FaceTimer::GrantLapse);
  EXPECT_EQ(face_timer(kPaper, Face{FaceStatus::Reserved, true}), FaceTimer::None);
  EXPECT_EQ(face_timer(kHardened, Face{FaceStatus::Broadcasting, true}), FaceTimer::None);
  const Face reserved{FaceStatus::Reserved, true};
  EXPECT_TRUE(restarts_timer(kHardened, reserved, FaceEvent::DockingReadyReceived, {false, true}));
  EXPECT_FALSE(restarts_timer(kHardened, reserved, FaceEvent::DockingReadyReceived, {true, false}));
  EXPECT_EQ(expiry_event(FaceTimer::GrantLapse), FaceEvent::GrantTimeout);
}

}  // namespace
}  // namespace morphcheck::model
