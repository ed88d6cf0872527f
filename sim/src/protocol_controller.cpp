#include "morphcheck/sim/protocol_controller.hpp"

#include <algorithm>
#include <optional>
#include <utility>

namespace morphcheck::sim {

namespace {

using model::Message;
using model::NewcomerEvent;
using model::RobotEvent;
using model::SwarmState;
using organisms::Side;

// Sensing thresholds (ControllerTimers, protocol_controller.hpp).
constexpr int kRecruitmentGonePeriods = ControllerTimers::recruitment_gone_periods;
constexpr int kBeaconLostSteps = ControllerTimers::beacon_lost_steps;
constexpr double kInPositionM = 0.03;           // a face's proximity sensors both see a robot within 3 cm
constexpr std::uint64_t kSocketForgetSteps = ControllerTimers::socket_forget_steps;
constexpr int kChildGoneSteps = ControllerTimers::child_gone_steps;
constexpr int kDockingStuckFactor = ControllerTimers::docking_stuck_factor;

constexpr Face face_of(Side s) {
  switch (s) {
    case Side::Back: return Face::back;
    case Side::Left: return Face::left;
    case Side::Right: return Face::right;
  }
  return Face::back;
}
constexpr std::array<Side, 3> kSides{Side::Back, Side::Left, Side::Right};

bool face_in_position(const SensorReadings& s, Face f) {
  return s.proximity[sensor_index(f, 0)] < kInPositionM && s.proximity[sensor_index(f, 1)] < kInPositionM;
}

}  // namespace

void Bus::advance() {
  for (std::size_t i = 0; i < now_.size(); ++i) {
    now_[i].clear();
    for (BusMessage& m : next_[i]) {
      if (drop_ && drop_(static_cast<BodyId>(i), m)) continue;
      if (loss_ > 0.0) {
        // splitmix64: the bus's own stream, so bus-loss leaves the world's draws alone.
        rng_state_ += 0x9e3779b97f4a7c15ull;
        std::uint64_t z = rng_state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        if (static_cast<double>(z >> 11) / 9007199254740992.0 < loss_) continue;
      }
      now_[i].push_back(std::move(m));
    }
    next_[i].clear();
  }
}

std::vector<BusMessage> Bus::take(BodyId robot) {
  if (robot >= now_.size()) return {};
  return std::exchange(now_[robot], {});
}

void Bus::set_loss(double chance, std::uint64_t seed) {
  loss_ = chance;
  rng_state_ = seed;
}

ProtocolController::ProtocolController(const Shared* shared) : shared_(shared), robot_(shared->knowledge) {
  grantee_.fill(kNoBody);
  child_at_.fill(kNoBody);
}

// Back in the swarm after disassembly: the sensing memory of organism mode
// goes (the core has already reset the robot's protocol state).
void ProtocolController::forget_organism() {
  seed_ = false;
  seeking_ = Seeking::no;
  latch_seen_.fill(LatchState::open);
  lock_requested_.fill(false);
  lock_requested_now_.fill(false);
  docking_steps_ = 0;
  grantee_.fill(kNoBody);
  child_at_.fill(kNoBody);
  child_link_open_steps_.fill(0);
  beacon_missing_steps_ = 0;
  recover_running_ = false;
}

model::RobotOutput ProtocolController::feed(const RobotEvent& e) {
  model::RobotOutput o = robot_.handle(e);
  if (shared_->on_event) shared_->on_event(self_, e, o);
  return o;
}

void ProtocolController::send(ControlOutput& out, Message m, FaceMask faces, BodyId to) {
  if (m == Message::None || faces == 0) return;
  out.messages.push_back({kind_of(m), faces, to});
}

ControlOutput ProtocolController::control(const ControlInput& in) {
  ControlOutput out;
  self_ = in.self;
  for (Message m : pending_) send(out, m, bit(Face::front));
  pending_.clear();
  if (disassembly_ordered_) {
    disassembly_ordered_ = false;
    if (robot_.in_organism() && !robot_.disassembling()) {
      for (Face f : kFaces) {
        const FaceLink& l = in.sensors.links[index(f)];
        // Closed, or already opening: a leaf called earlier in this step may have started to undock.
        child_at_[index(f)] = f != Face::front && l.latch != LatchState::open ? l.partner : kNoBody;
      }
      child_link_open_steps_.fill(0);
      const model::RobotOutput o = feed(RobotEvent::of(model::DisassemblyInput{model::DisassemblyEvent::Required}));
      if (o.handled) act_on(o.disassembly, in, out);
    }
  }
  if (leaving_ != Leaving::no && !robot_.in_organism()) {
    if (in.sensors.links[index(Face::front)].latch != LatchState::open) {  // wait for our lock to open
      out.state = std::string(model::to_string(robot_.swarm().state));
      return out;
    }
    if (leaving_ == Leaving::pending) recover_.start(in.def, in.rng);
    leaving_ = Leaving::running;
    out.wheels = recover_.step(in.def);
    if (recover_.done()) leaving_ = Leaving::no;
    out.state = std::string(model::to_string(robot_.swarm().state));
    return out;
  }
  if (robot_.in_organism()) {
    organism_step(in, out);
  } else if (seeking_ != Seeking::no) {
    seek_socket(in, out);
  } else {
    swarm_step(in, out);
  }
  return out;
}

// The seed's choice (table 2, #13) is the environment's, not the protocol's:
// the first robot that docks onto the power socket becomes the seed.
void ProtocolController::seek_socket(const ControlInput& in, ControlOutput& out) {
  const SensorReadings& s = in.sensors;
  out.state = "Flocking";
  const FaceLink& front = s.links[index(Face::front)];
  if (front.latch == LatchState::closed && front.partner == shared_->socket && shared_->seed != in.self) {
    // Two locks onto the socket closed together: only one robot is the seed.
    out.latches.push_back({Face::front, LatchRequest::Action::unlock});
    seeking_ = Seeking::no;
    leaving_ = Leaving::pending;
    return;
  }
  if (front.latch == LatchState::closed && front.partner == shared_->socket) {
    seed_ = true;
    seeking_ = Seeking::no;
    feed(RobotEvent::become_seed(shared_->shape));
    latch_seen_.fill(LatchState::open);
    organism_step(in, out);
    return;
  }
  for (const HeardMessage& m : s.messages) {
    if (m.message.kind == kSocketSignal) {
      bearing_ = m.bearing;
      socket_heard_step_ = in.step;
    }
  }
  const bool closing = front.latch == LatchState::closing;
  if (!closing && (shared_->socket_taken || in.step - socket_heard_step_ > kSocketForgetSteps)) {
    seeking_ = Seeking::no;
    out.wheels = walk_.step(s, in.def, in.rng);
    return;
  }
  if (seeking_ == Seeking::docking) {
    out.wheels = docking_approach(s, in.def);
    if (front.latch == LatchState::open && latch_seen_[0] != LatchState::open) seeking_ = Seeking::socket;  // it failed
    latch_seen_[0] = front.latch;
    // Flush against something that is not the socket's face (a robot, a
    // wall, the socket's corner): the lock never starts. Back off, wander.
    if (front.latch == LatchState::open && ++docking_steps_ > 2 * in.def.docking_steps) {
      docking_steps_ = 0;
      seeking_ = Seeking::no;
      leaving_ = Leaving::pending;
    }
    return;
  }
  const AlignCommand a = align_to_beacon(s, in.def);
  const bool flush = s.proximity[sensor_index(Face::front, 0)] < in.def.dock_gap_tolerance_m &&
                     s.proximity[sensor_index(Face::front, 1)] < in.def.dock_gap_tolerance_m;
  if (a.beacon_seen || flush) {
    out.wheels = a.wheels;
    if (a.in_position || flush) {
      out.latches.push_back({Face::front, LatchRequest::Action::lock});
      seeking_ = Seeking::docking;
      docking_steps_ = 0;
      latch_seen_[0] = LatchState::open;
    }
  } else {
    out.wheels = head_for_bearing(bearing_, in.def.wander_speed_mps, in.def);
    bearing_ *= 0.8;  // heard every 10 steps; assume we have been turning towards it meanwhile
  }
  if (stall_.update(out.wheels, s)) {  // stuck on the way (the socket is crowded): back off and wander
    seeking_ = Seeking::no;
    leaving_ = Leaving::pending;
  }
}

void ProtocolController::swarm_step(const ControlInput& in, ControlOutput& out) {
  const SensorReadings& s = in.sensors;
  const FaceLink& front = s.links[index(Face::front)];
  // A latch closed on our front (table 2, #8).
  if (front.latch == LatchState::closed && front.partner != shared_->socket) {
    const model::RobotOutput o = feed(RobotEvent::of(NewcomerEvent::LockSensed));
    if (o.joined) {
      ++counters_.dockings;
      latch_seen_.fill(LatchState::open);
      out.state = std::string(model::to_string(robot_.organism().state()));
      return;
    }
    out.state = std::string(model::to_string(robot_.swarm().state));
    return;  // welded but the core did not take it: hold still
  }
  for (const HeardMessage& m : s.messages) {
    const auto kind = static_cast<Message>(m.message.kind);
    if (m.message.kind == kSocketSignal) {
      if (robot_.swarm().state == SwarmState::Flocking && !shared_->socket_taken) {
        seeking_ = Seeking::socket;
        bearing_ = m.bearing;
        socket_heard_step_ = in.step;
      }
      continue;
    }
    switch (kind) {
      case Message::Recruitment:
        recruitment_heard_step_ = in.step;
        bearing_ = m.bearing;
        act_on(feed(RobotEvent::of(NewcomerEvent::HeardRecruitment)), in, out);
        break;
      case Message::Expelling:
        if (const auto o = feed(RobotEvent::of(NewcomerEvent::HeardExpelling)); o.handled) {
          ++counters_.expellings;
          act_on(o, in, out);
        }
        break;
      case Message::Grant:
        // Addressed: a robot beside the grantee overhears it and lets it be.
        if (m.message.to == in.self) act_on(feed(RobotEvent::of(NewcomerEvent::Granted)), in, out);
        break;
      case Message::ReleaseAck:  // on whatever face it reaches, but addressed to the robot that released
        if (m.message.to == in.self) act_on(feed(RobotEvent::of(NewcomerEvent::ReleaseAcked)), in, out);
        break;
      default:
        break;
    }
  }
  if (seeking_ != Seeking::no) {
    seek_socket(in, out);
    return;
  }
  const AlignCommand a = align_to_beacon(s, in.def);
  const auto period = static_cast<std::uint64_t>(in.def.recruitment_period_steps);
  switch (robot_.swarm().state) {
    case SwarmState::LocateBeacon:
      if (a.beacon_seen) {
        beacon_missing_steps_ = 0;
        act_on(feed(RobotEvent::of(NewcomerEvent::BeaconSeen)), in, out);
      } else if (in.step - recruitment_heard_step_ > kRecruitmentGonePeriods * period) {
        act_on(feed(RobotEvent::of(NewcomerEvent::RecruitmentGone)), in, out);
      }
      break;
    case SwarmState::Alignment:
      beacon_missing_steps_ = a.beacon_seen ? 0 : beacon_missing_steps_ + 1;
      if (beacon_missing_steps_ > kBeaconLostSteps) {
        act_on(feed(RobotEvent::of(NewcomerEvent::BeaconLost)), in, out);
      } else if (a.in_position) {
        act_on(feed(RobotEvent::of(NewcomerEvent::Aligned)), in, out);
      }
      break;
    case SwarmState::Docking: {
      const int give_up = shared_->docking_give_up_steps < 0 ? kDockingStuckFactor * in.def.docking_steps
                                                             : shared_->docking_give_up_steps;
      if (give_up > 0 && front.latch == LatchState::open && ++docking_steps_ > give_up) {
        docking_steps_ = 0;
        if (const auto o = feed(RobotEvent::of(NewcomerEvent::Stalled)); o.handled) {
          ++counters_.recoveries;
          ++counters_.give_ups;
          act_on(o, in, out);
        }
      }
      break;
    }
    case SwarmState::Recover:
      if (!recover_running_ || recover_.done()) act_on(feed(RobotEvent::of(NewcomerEvent::Recovered)), in, out);
      break;
    default:
      break;
  }
  // Motion by the state the core is in now.
  const SwarmState st = robot_.swarm().state;
  if (st != SwarmState::Recover) recover_running_ = false;
  if (st != SwarmState::Docking) docking_steps_ = 0;
  switch (st) {
    case SwarmState::Flocking: out.wheels = walk_.step(s, in.def, in.rng); break;
    case SwarmState::LocateBeacon:
      out.wheels = head_for_bearing(bearing_, in.def.wander_speed_mps, in.def);
      bearing_ *= 0.8;
      break;
    case SwarmState::Alignment: out.wheels = a.wheels; break;
    case SwarmState::Docking: out.wheels = docking_approach(s, in.def); break;
    case SwarmState::Recover:
      if (!recover_running_) {
        recover_.start(in.def, in.rng);
        recover_running_ = true;
      }
      out.wheels = recover_.step(in.def);
      break;
  }
  // The stall detector (table 2, #11); the core says in which states it counts.
  if (st != SwarmState::Recover && stall_.update(out.wheels, s)) {
    if (const auto o = feed(RobotEvent::of(NewcomerEvent::Stalled)); o.handled) {
      ++counters_.recoveries;
      act_on(o, in, out);
      // The manoeuvre starts now: at the next step the state switch above
      // would otherwise find no recover running and take it as done (a
      // stalled robot "recovered" in one period without moving; found by
      // the replay, docs/findings.md).
      if (robot_.swarm().state == SwarmState::Recover) {
        recover_.start(in.def, in.rng);
        recover_running_ = true;
      }
    }
  }
  // What the core keeps repeating, once a period, staggered by robot.
  if ((in.step + in.self) % period == 0) {
    const model::Repeats r = robot_.repeats();
    if (r.expelling) send(out, Message::Expelling, 0x0f);
    if (r.in_range) send(out, Message::InRange, bit(Face::front));
    if (r.docking_ready) send(out, Message::DockingReady, bit(Face::front));
    // After the recover turn the front no longer faces the recruiter: the release goes out of every face.
    if (r.release) send(out, Message::Release, 0x0f);
  }
  out.state = std::string(model::to_string(robot_.swarm().state));
}

void ProtocolController::act_on(const model::RobotOutput& o, const ControlInput&, ControlOutput& out) {
  if (!o.handled) return;
  // Expelling is for every robot around; the others go to the recruiter ahead.
  send(out, o.sent, o.sent == Message::Expelling ? FaceMask{0x0f} : bit(Face::front));
}

void ProtocolController::organism_step(const ControlInput& in, ControlOutput& out) {
  if (robot_.disassembling()) {
    disassembly_step(in, out);
    return;
  }
  const SensorReadings& s = in.sensors;
  const BodyId self = in.self;
  auto neighbour_face = [&](BodyId b) -> std::optional<Face> {
    for (Face f : kFaces) {
      if (s.links[index(f)].latch == LatchState::closed && s.links[index(f)].partner == b) return f;
    }
    return std::nullopt;
  };
  // Bus messages are carried over the links the world reports.
  auto propagate = [&](const model::OrganismStep& st) {
    if (!st.propagate) return;
    for (Face f : kFaces) {
      const FaceLink& l = s.links[index(f)];
      if (l.latch != LatchState::closed || l.partner == shared_->socket) continue;
      if (f == Face::front && st.propagate_except_parent) continue;
      if (f != Face::front && st.propagate_except_side && face_of(*st.propagate_except_side) == f) continue;
      shared_->bus->post(l.partner, {BusMessage::Kind::NewRobotAttached, self, {}, {}, st.attached_count});
    }
  };
  auto link_of = [&](Face f) {
    for (Side side : kSides) {
      if (face_of(side) == f) return model::bus_link(false, side);
    }
    return model::kFrontLink;
  };
  auto handle = [&](const model::OrganismInput& input, std::string sequence = {}) {
    const model::RobotOutput o = feed(RobotEvent::of(input, std::move(sequence)));
    if (!o.handled) return o;
    const model::OrganismStep& st = o.organism;
    if (input.event == model::OrganismEvent::Face && st.face.try_lock) {
      const Face f = face_of(input.side);
      out.latches.push_back({f, LatchRequest::Action::lock});
      lock_requested_now_[index(f)] = true;
    }
    if (st.child_side) {
      const FaceLink& l = s.links[index(face_of(*st.child_side))];
      if (l.partner != kNoBody) {
        shared_->bus->post(l.partner, {BusMessage::Kind::OrganismInfo, self, st.to_child.info,
                                       std::string(st.to_child.sequence)});
      }
    }
    propagate(st);
    return o;
  };
  for (BusMessage& m : shared_->bus->take(self)) {
    model::OrganismInput input;
    if (m.kind == BusMessage::Kind::OrganismInfo) {
      input.event = model::OrganismEvent::InfoReceived;
      input.handover.info = m.info;
      input.handover.sequence = m.sequence;
      if (handle(input, m.sequence).ack_info) shared_->bus->post(m.from, {BusMessage::Kind::InfoAck, self, {}, {}});
    } else if (m.kind == BusMessage::Kind::InfoAck) {
      const auto f = neighbour_face(m.from);
      for (Side side : kSides) {
        if (f && face_of(side) == *f) feed(RobotEvent::info_acked(side));
      }
    } else if (m.kind == BusMessage::Kind::AttachedAck) {
      if (const auto f = neighbour_face(m.from)) feed(RobotEvent::attached_acked(link_of(*f), m.attached_count));
    } else {
      const auto f = neighbour_face(m.from);
      if (!f) continue;
      input.event = model::OrganismEvent::NewRobotAttached;
      input.from_parent = *f == Face::front;
      input.attached_count = m.attached_count;
      for (Side side : kSides) {
        if (face_of(side) == *f) input.side = side;
      }
      if (handle(input).ack_attached) {
        shared_->bus->post(m.from, {BusMessage::Kind::AttachedAck, self, {}, {}, m.attached_count});
      }
    }
  }
  auto face_event = [&](Side side, model::FaceEvent e, model::FaceInput fi = {}) {
    model::OrganismInput input;
    input.event = model::OrganismEvent::Face;
    input.side = side;
    input.face_event = e;
    input.face_input = fi;
    return handle(input);
  };
  // IR messages heard on a face.
  for (const HeardMessage& m : s.messages) {
    const auto kind = static_cast<Message>(m.message.kind);
    model::FaceEvent e;
    if (kind == Message::InRange) e = model::FaceEvent::InRangeReceived;
    else if (kind == Message::DockingReady) e = model::FaceEvent::DockingReadyReceived;
    else if (kind == Message::Release) e = model::FaceEvent::ReleaseReceived;
    else continue;
    for (Side side : kSides) {
      const Face f = face_of(side);
      if (!has(m.channels, f)) continue;
      const bool from_grantee = m.message.sender == grantee_[index(f)];
      const auto o = face_event(side, e, {face_in_position(s, f), from_grantee});
      if (!o.handled) continue;
      // The grant and the acknowledgement answer the robot that spoke.
      if (o.organism.face.grant) {
        grantee_[index(f)] = m.message.sender;
        send(out, Message::Grant, bit(f), m.message.sender);
      }
      if (o.organism.face.ack_release) send(out, Message::ReleaseAck, bit(f), m.message.sender);
    }
  }
  // The locks this robot started: closed, or failed (back to open).
  for (Side side : kSides) {
    const Face f = face_of(side);
    const LatchState now = s.links[index(f)].latch;
    if (latch_seen_[index(f)] == LatchState::closing && now == LatchState::closed) face_event(side, model::FaceEvent::LockClosed);
    // A lock that failed to close, or that found nobody in its capture zone
    // and never started closing, failed (the docking unit reports both).
    const bool never_started = lock_requested_[index(f)] && latch_seen_[index(f)] == LatchState::open;
    if ((latch_seen_[index(f)] == LatchState::closing || never_started) && now == LatchState::open) {
      face_event(side, model::FaceEvent::LockFailed);
    }
    // A request made in this step is judged at the next one: the world
    // starts a lock after the controllers have run (judging it now failed
    // every lock at once, before it could start).
    lock_requested_[index(f)] = lock_requested_now_[index(f)];
    lock_requested_now_[index(f)] = false;
    latch_seen_[index(f)] = now;
  }
  // Timers (T_i while a face is paused, hardened T_g while it is reserved):
  // the core runs them; one tick per control period.
  for (const RobotEvent& due : robot_.tick()) handle(due.organism);
  // Decide every control step (table 2, #9).
  handle(model::OrganismInput{});
  // Beacons, MSG-Recruitment and (hardened) MSG-Expelling per face, from the core's faces.
  const auto period = static_cast<std::uint64_t>(in.def.recruitment_period_steps);
  FaceMask recruit = 0, expel = 0;
  for (Side side : kSides) {
    const model::Face& face = robot_.organism().face(side);
    if (face.beacon) out.beacons |= bit(face_of(side));
    if (model::recruits(face)) recruit |= bit(face_of(side));
    if (model::expels(shared_->knowledge->protocol, face)) expel |= bit(face_of(side));
  }
  if (in.step % period == 0) {
    send(out, Message::Recruitment, recruit);
    send(out, Message::Expelling, expel);
    // Hardened: the handover goes again until the child acknowledges it.
    for (Side side : kSides) {
      const auto& h = robot_.repeated_handover(side);
      const FaceLink& l = s.links[index(face_of(side))];
      if (!h || l.latch != LatchState::closed) continue;
      shared_->bus->post(l.partner, {BusMessage::Kind::OrganismInfo, self, h->info, std::string(h->sequence)});
    }
    // Hardened single entry: so does MSG-NewRobotAttached, on each link, until acknowledged.
    for (Face f : kFaces) {
      const int count = robot_.repeated_attached(link_of(f));
      const FaceLink& l = s.links[index(f)];
      if (count == 0 || l.latch != LatchState::closed || l.partner == shared_->socket) continue;
      shared_->bus->post(l.partner, {BusMessage::Kind::NewRobotAttached, self, {}, {}, count});
    }
  }
  out.state = std::string(model::to_string(robot_.organism().state()));
}

// Disassembly (table 2, #5 and #6): the core decides when to unlock, back
// off and send MSG-UnDocked; this senses what it needs (MSG-UnDocked heard
// on a face and from whom, the links of the docking units, the back-off done)
// and acts (the unlock request, the back-off skill, the message).
void ProtocolController::disassembly_step(const ControlInput& in, ControlOutput& out) {
  using model::DisassemblyEvent;
  const SensorReadings& s = in.sensors;
  (void)shared_->bus->take(in.self);  // nothing on the bus concerns a disassembling robot
  auto feed_disassembly = [&](model::DisassemblyInput d) {
    const model::RobotOutput o = feed(RobotEvent::of(d));
    if (!o.handled) return;
    if (d.event == DisassemblyEvent::UnDockedReceived) ++counters_.undocked_heard;
    if (d.event == DisassemblyEvent::ChildLinkLost) ++counters_.children_lost;
    act_on(o.disassembly, in, out);
  };
  for (const HeardMessage& m : s.messages) {
    if (static_cast<Message>(m.message.kind) != Message::UnDocked) continue;
    for (Side side : kSides) {
      const Face f = face_of(side);
      if (!has(m.channels, f) || !robot_.disassembling()) continue;
      feed_disassembly({DisassemblyEvent::UnDockedReceived, side, m.message.sender == child_at_[index(f)]});
    }
  }
  for (Side side : kSides) {
    const Face f = face_of(side);
    int& open_steps = child_link_open_steps_[index(f)];
    const bool waiting = robot_.disassembling() && robot_.disassembly().child_on(side);
    open_steps = waiting && s.links[index(f)].latch == LatchState::open ? open_steps + 1 : 0;
    if (open_steps >= kChildGoneSteps) {
      open_steps = 0;
      feed_disassembly({DisassemblyEvent::ChildLinkLost, side});
    }
  }
  if (robot_.disassembling()) {
    switch (robot_.disassembly().phase) {
      case model::DisassemblyPhase::Unlocking:
        if (s.links[index(Face::front)].latch == LatchState::open) feed_disassembly({DisassemblyEvent::FrontUnlocked});
        break;
      case model::DisassemblyPhase::BackingOff:
        if (back_off_.done()) feed_disassembly({DisassemblyEvent::BackedOff});
        break;
      case model::DisassemblyPhase::Waiting:
        break;
    }
  }
  if (robot_.disassembling() && robot_.disassembly().phase == model::DisassemblyPhase::BackingOff) {
    out.wheels = back_off_.step(in.def);
  }
  out.state = robot_.in_organism() ? "Disassembly" : std::string(model::to_string(robot_.swarm().state));
}

void ProtocolController::act_on(const model::DisassemblyStep& d, const ControlInput& in, ControlOutput& out) {
  if (d.unlock_front) out.latches.push_back({Face::front, LatchRequest::Action::unlock});
  if (d.back_off) back_off_.start(in.def);
  // MSG-UnDocked goes out of the front, which still faces the robot it was docked to.
  send(out, d.sent, bit(Face::front));
  if (d.leaves_organism) {
    ++counters_.undockings;
    forget_organism();
  }
}

}  // namespace morphcheck::sim
