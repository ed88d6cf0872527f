#include "morphcheck/model/robot.hpp"

#include <array>

namespace morphcheck::model {

std::shared_ptr<const Knowledge> Knowledge::of(const ProtocolDef& def, const organisms::Tree& target) {
  return std::make_shared<const Knowledge>(Knowledge{def, target, SingleEntryPlan::of(target)});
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
      if (in_organism_) break;
      in_organism_ = true;
      sequence_ = knowledge_->target.sequence();
      organism_ = seed_robot(def, knowledge_->plan, sequence_);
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
      if (!in_organism_) break;
      OrganismInput in = e.organism;
      if (in.event == OrganismEvent::InfoReceived && def.strategy == Strategy::MultipleEntries) {
        // The robot keeps its own copy of what came over the bus.
        if (organism_.informed) break;
        sequence_ = e.sequence;
        in.handover.sequence = sequence_;
      }
      out.organism = organism_step(def, knowledge_->plan, organism_, in);
      if (!out.organism.handled) break;
      out.handled = true;
      organism_ = out.organism.next;
      break;
    }
  }
  return out;
}

Repeats Robot::repeats() const { return in_organism_ ? Repeats{} : newcomer_repeats(knowledge_->protocol, swarm_); }

std::string Robot::describe() const {
  return in_organism_ ? model::describe(organism_, knowledge_->protocol.strategy, &knowledge_->target)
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
  OrganismInput in;
  if (w.name == "decide") {
    in.event = OrganismEvent::Decide;
    return RobotEvent::of(in);
  }
  if (w.name == "new-robot-attached") {
    in.event = OrganismEvent::NewRobotAttached;
    in.from_parent = w.face == "front";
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
