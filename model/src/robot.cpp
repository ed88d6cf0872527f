#include "morphcheck/model/robot.hpp"

#include <array>
#include <stdexcept>

namespace morphcheck::model {

std::shared_ptr<const Knowledge> Knowledge::of(const ProtocolDef& def, const organisms::Tree& target) {
  return of(def, std::vector<organisms::Tree>{target});
}

std::shared_ptr<const Knowledge> Knowledge::of(const ProtocolDef& def, const std::vector<organisms::Tree>& shapes,
                                               FaceTimerSteps timers) {
  if (shapes.empty()) throw std::invalid_argument("Knowledge::of: no shape");
  Knowledge k{def, shapes.front(), SingleEntryPlan::of(shapes.front()), {}, timers};
  for (const organisms::Tree& t : shapes) k.shapes.push_back({t, SingleEntryPlan::of(t)});
  return std::make_shared<const Knowledge>(std::move(k));
}

RobotEvent RobotEvent::of(const OrganismInput& in, std::string sequence) {
  RobotEvent r;
  r.type = Type::Organism;
  r.organism = in;
  r.sequence = std::move(sequence);
  return r;
}

Robot::Robot(std::shared_ptr<const Knowledge> knowledge) : knowledge_(std::move(knowledge)) {}

RobotOutput Robot::handle(const RobotEvent& e) {
  const ProtocolDef& def = knowledge_->protocol;
  RobotOutput out;
  switch (e.type) {
    case RobotEvent::Type::BecomeSeed:
      if (in_organism_ || e.shape < 0 || e.shape >= static_cast<int>(knowledge_->shapes.size())) break;
      in_organism_ = true;
      shape_ = e.shape;
      sequence_ = known_shape().tree.sequence();
      organism_ = seed_robot(def, known_shape().plan, sequence_);
      seed_ = true;
      out.handled = true;
      break;
    case RobotEvent::Type::Newcomer: {
      if (in_organism_) break;
      const NewcomerStep step = newcomer_step(def, swarm_, e.newcomer);
      if (!step.handled) break;
      out.handled = true;
      out.sent = step.sent;
      swarm_ = step.next;
      if (step.joins_organism) {
        in_organism_ = true;
        out.joined = true;
        organism_ = newly_docked_robot();
      }
      break;
    }
    case RobotEvent::Type::Organism: {
      // A disassembling robot neither recruits nor counts newcomers.
      if (!in_organism_ || disassembling_) break;
      OrganismInput in = e.organism;
      const bool hardened = def.variant == Variant::Hardened;
      if (in.event == OrganismEvent::InfoReceived) {
        // Hardened: every copy is acknowledged, so the recruiter stops repeating it.
        if (organism_.informed) {
          out.ack_info = hardened;
          out.handled = hardened;
          break;
        }
        // The handover names the shape the seed chose (paper §4.2: the
        // organism index); an index this robot does not know is no info.
        const int index = in.handover.info.organism_index;
        if (index < 0 || index >= static_cast<int>(knowledge_->shapes.size())) break;
        out.ack_info = hardened;
        shape_ = index;
        if (def.strategy == Strategy::MultipleEntries) {
          // The robot keeps its own copy of what came over the bus.
          sequence_ = e.sequence;
          in.handover.sequence = sequence_;
        }
      }
      out.organism = organism_step(def, known_shape().plan, organism_, in);
      const OrganismRobot before = organism_;
      if (out.organism.handled) organism_ = out.organism.next;
      update_timers(before, in, out.organism.handled);
      if (!out.organism.handled) break;
      out.handled = true;
      if (out.organism.child_side) {
        out.organism.to_child.info.organism_index = shape_;
        if (hardened) unacked_[static_cast<int>(*out.organism.child_side)] = out.organism.to_child;
      }
      // Hardened: every copy of MSG-NewRobotAttached is acknowledged, a repeat included.
      out.ack_attached = hardened && in.event == OrganismEvent::NewRobotAttached && in.attached_count > 0;
      if (hardened) repeat_attached(out.organism);
      break;
    }
    case RobotEvent::Type::AttachedAcked: {
      if (!in_organism_ || e.acked_link < 0 || e.acked_link >= kBusLinks) break;
      int& pending = attached_unacked_[static_cast<std::size_t>(e.acked_link)];
      if (pending == 0 || e.acked_count < pending) break;  // an older copy's acknowledgement
      pending = 0;
      out.handled = true;
      break;
    }
    case RobotEvent::Type::InfoAcked: {
      auto& pending = unacked_[static_cast<int>(e.acked)];
      if (!in_organism_ || !pending) break;
      pending.reset();
      out.handled = true;
      break;
    }
    case RobotEvent::Type::Disassembly: {
      if (!in_organism_) break;
      if (e.disassembly.event == DisassemblyEvent::Required) {
        if (disassembling_) break;
        organism_ = stop_recruiting(organism_);
        timer_left_ = {};
        unacked_ = {};  // the organism is done growing: no handover is repeated
        attached_unacked_ = {};
        out.disassembly = begin_disassembly(def, organism_);
        disassembling_ = true;
      } else {
        if (!disassembling_) break;
        out.disassembly = disassembly_step(def, disassembly_, e.disassembly);
        if (!out.disassembly.handled) break;
      }
      out.handled = true;
      disassembly_ = out.disassembly.next;
      if (out.disassembly.leaves_organism) {
        // Table 2 #6: back in swarm mode, in Flocking; its identity is reset
        // ("reset to null whenever it undocks", §4.2).
        in_organism_ = false;
        disassembling_ = false;
        disassembly_ = {};
        organism_ = {};
        timer_left_ = {};
        unacked_ = {};
        attached_unacked_ = {};
        seed_ = false;
        swarm_ = Newcomer{};
        sequence_.clear();
        shape_ = 0;
      }
      break;
    }
  }
  return out;
}

void Robot::repeat_attached(const OrganismStep& step) {
  if (!step.propagate || step.attached_count <= 0) return;
  // The links the core passes the copy on to: each child's face (not the
  // one it came in on, nor a new child's, who is handed its info instead)
  // and the front, unless it came from there or this is the seed.
  for (Side s : organisms::kAllSides) {
    if (step.propagate_except_side == s || organism_.face(s).status != FaceStatus::Filled) continue;
    attached_unacked_[static_cast<std::size_t>(s)] = step.attached_count;
  }
  if (!seed_ && !step.propagate_except_parent) attached_unacked_[kFrontLink] = step.attached_count;
}

void Robot::update_timers(const OrganismRobot& before, const OrganismInput& in, bool handled) {
  const ProtocolDef& def = knowledge_->protocol;
  for (Side s : organisms::kAllSides) {
    const int i = static_cast<int>(s);
    const FaceTimer now = face_timer(def, organism_.face(s));
    if (now == FaceTimer::None) {
      timer_left_[i] = 0;
      continue;
    }
    const bool entered = handled && face_timer(def, before.face(s)) != now;
    // A restart need not change the face: a hardened grantee's MSG-DockingReady
    // heard out of position is not acted on, but the grantee has spoken.
    const bool restarted = in.event == OrganismEvent::Face && in.side == s &&
                           restarts_timer(def, before.face(s), in.face_event, in.face_input);
    if (entered || restarted) timer_left_[i] = knowledge_->timers.of(now);
  }
}

std::vector<RobotEvent> Robot::tick() {
  std::vector<RobotEvent> due;
  if (!in_organism_ || disassembling_) return due;
  for (Side s : organisms::kAllSides) {
    int& left = timer_left_[static_cast<int>(s)];
    if (left == 0 || --left > 0) continue;
    OrganismInput in;
    in.event = OrganismEvent::Face;
    in.side = s;
    in.face_event = expiry_event(face_timer(knowledge_->protocol, organism_.face(s)));
    due.push_back(RobotEvent::of(in));
  }
  return due;
}

const KnownShape& Robot::known_shape() const { return knowledge_->shapes[static_cast<std::size_t>(shape_)]; }

Repeats Robot::repeats() const { return in_organism_ ? Repeats{} : newcomer_repeats(knowledge_->protocol, swarm_); }

std::string Robot::describe() const {
  if (disassembling_) return model::describe(disassembly_);
  return in_organism_ ? model::describe(organism_, knowledge_->protocol.strategy, &known_shape().tree)
                      : model::describe(swarm_);
}

// ---- the words traces use ----------------------------------------------------

namespace {

std::string_view face_word(Side s) { return organisms::side_name(s); }

std::optional<Side> side_from_word(std::string_view w) {
  for (Side s : organisms::kAllSides) {
    if (organisms::side_name(s) == w) return s;
  }
  return std::nullopt;
}

}  // namespace

EventWords words_of(const RobotEvent& e) {
  EventWords w;
  switch (e.type) {
    case RobotEvent::Type::BecomeSeed: w.name = "become-seed"; break;
    case RobotEvent::Type::InfoAcked:
      w.name = "organism-info-acked";
      w.face = std::string(face_word(e.acked));
      break;
    case RobotEvent::Type::AttachedAcked:
      w.name = "new-robot-attached-acked";
      w.face = e.acked_link == kFrontLink ? "front" : std::string(face_word(static_cast<Side>(e.acked_link)));
      w.count = e.acked_count;
      break;
    case RobotEvent::Type::Disassembly: {
      const DisassemblyEvent de = e.disassembly.event;
      w.name = std::string(event_name(de));
      if (de == DisassemblyEvent::UnDockedReceived || de == DisassemblyEvent::ChildLinkLost) {
        w.face = std::string(face_word(e.disassembly.side));
      }
      if (e.disassembly.from_child) w.name += ":from-child";
      break;
    }
    case RobotEvent::Type::Newcomer: w.name = std::string(event_name(e.newcomer)); break;
    case RobotEvent::Type::Organism:
      switch (e.organism.event) {
        case OrganismEvent::Decide: w.name = "decide"; break;
        case OrganismEvent::Face:
          w.name = std::string(event_name(e.organism.face_event));
          w.face = std::string(face_word(e.organism.side));
          w.in_position = e.organism.face_input.in_position;
          if (e.organism.face_input.from_grantee) w.name += ":from-grantee";
          break;
        case OrganismEvent::NewRobotAttached:
          w.name = "new-robot-attached";
          w.face = e.organism.from_parent ? "front" : std::string(face_word(e.organism.side));
          if (e.organism.attached_count > 0) w.count = e.organism.attached_count;
          break;
        case OrganismEvent::InfoReceived: {
          w.name = "organism-info";
          // Single entry hands over a count (at least 2), multiple entries a sequence.
          const std::string_view seq = e.sequence.empty() ? e.organism.handover.sequence : std::string_view(e.sequence);
          if (e.organism.handover.info.count > 0) {
            w.count = e.organism.handover.info.count;
          } else {
            w.sequence = std::string(seq);
          }
          break;
        }
      }
      break;
  }
  return w;
}

std::optional<RobotEvent> event_from_words(const EventWords& w) {
  if (w.name == "become-seed") return RobotEvent::become_seed();
  for (int i = 0; i < kNewcomerEvents; ++i) {
    const auto e = static_cast<NewcomerEvent>(i);
    if (event_name(e) == w.name) return RobotEvent::of(e);
  }
  {
    std::string_view name = w.name;
    const std::string_view child_suffix = ":from-child";
    const bool from_child = name.ends_with(child_suffix);
    if (from_child) name.remove_suffix(child_suffix.size());
    for (int i = 0; i < kDisassemblyEvents; ++i) {
      const auto de = static_cast<DisassemblyEvent>(i);
      if (event_name(de) != name) continue;
      DisassemblyInput d{de, Side::Back, from_child};
      if (de == DisassemblyEvent::UnDockedReceived || de == DisassemblyEvent::ChildLinkLost) {
        const auto s = side_from_word(w.face);
        if (!s) return std::nullopt;
        d.side = *s;
      }
      return RobotEvent::of(d);
    }
  }
  OrganismInput in;
  if (w.name == "organism-info-acked") {
    const auto s = side_from_word(w.face);
    if (!s) return std::nullopt;
    return RobotEvent::info_acked(*s);
  }
  if (w.name == "new-robot-attached-acked") {
    if (!w.count) return std::nullopt;
    if (w.face == "front") return RobotEvent::attached_acked(kFrontLink, *w.count);
    const auto s = side_from_word(w.face);
    if (!s) return std::nullopt;
    return RobotEvent::attached_acked(static_cast<int>(*s), *w.count);
  }
  if (w.name == "decide") {
    in.event = OrganismEvent::Decide;
    return RobotEvent::of(in);
  }
  if (w.name == "new-robot-attached") {
    in.event = OrganismEvent::NewRobotAttached;
    in.from_parent = w.face == "front";
    if (w.count) in.attached_count = *w.count;
    if (!in.from_parent) {
      const auto s = side_from_word(w.face);
      if (!s) return std::nullopt;
      in.side = *s;
    }
    return RobotEvent::of(in);
  }
  if (w.name == "organism-info") {
    in.event = OrganismEvent::InfoReceived;
    if (w.count) in.handover.info.count = *w.count;
    return RobotEvent::of(in, w.sequence.value_or(""));
  }
  std::string_view name = w.name;
  const std::string_view grantee_suffix = ":from-grantee";
  if (name.ends_with(grantee_suffix)) {
    in.face_input.from_grantee = true;
    name.remove_suffix(grantee_suffix.size());
  }
  for (int i = 0; i < kFaceEvents; ++i) {
    const auto fe = static_cast<FaceEvent>(i);
    if (event_name(fe) != name) continue;
    const auto s = side_from_word(w.face);
    if (!s) return std::nullopt;
    in.event = OrganismEvent::Face;
    in.face_event = fe;
    in.side = *s;
    in.face_input.in_position = w.in_position;
    return RobotEvent::of(in);
  }
  return std::nullopt;
}

}  // namespace morphcheck::model
