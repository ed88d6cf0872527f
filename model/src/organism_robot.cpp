#include "morphcheck/model/organism_robot.hpp"

#include <fmt/format.h>

namespace morphcheck::model {

std::string_view to_string(OrganismState s) { return s == OrganismState::Recruitment ? "Recruitment" : "InOrganism"; }

OrganismState OrganismRobot::state() const {
  for (const Face& f : faces) {
    if (recruiting(f)) return OrganismState::Recruitment;
  }
  return OrganismState::InOrganism;
}

OrganismRobot seed_robot(const ProtocolDef& def, const SingleEntryPlan& plan, std::string_view sequence) {
  OrganismRobot r;
  r.informed = true;
  if (def.strategy == Strategy::SingleEntry) {
    r.id = plan.sorted.empty() ? organisms::kNoNode : plan.sorted.front();
    r.count = 1;
  } else {
    r.sequence = sequence;
    r.branches = faces_to_open(sequence);
  }
  return r;
}

namespace {

/// Opens the faces the strategy asks for now; returns them.
SideList open_due_faces(const ProtocolDef& def, const SingleEntryPlan& plan, OrganismRobot& r) {
  SideList opened;
  const SideList due = def.strategy == Strategy::SingleEntry ? due_faces(def, plan, r.id, r.count) : r.branches;
  for (Side side : due) {
    const FaceStep fs = face_step(def, r.face(side), FaceEvent::Open);
    if (!fs.handled) continue;
    r.face(side) = fs.next;
    opened.push_back(side);
  }
  return opened;
}

}  // namespace

OrganismStep organism_step(const ProtocolDef& def, const SingleEntryPlan& plan, const OrganismRobot& robot,
                           const OrganismInput& in) {
  const bool single = def.strategy == Strategy::SingleEntry;
  OrganismStep step;
  step.next = robot;
  OrganismRobot& r = step.next;
  switch (in.event) {
    case OrganismEvent::Decide:
      // Algorithm 2 lines 5-8 (single entry: the entry the count points at
      // names this robot); for the seed under multiple entries, Algorithm 4
      // on the sequence it starts with.
      if (!r.informed) break;
      step.opened = open_due_faces(def, plan, r);
      step.handled = !step.opened.empty();
      break;
    case OrganismEvent::Face: {
      const FaceStep fs = face_step(def, r.face(in.side), in.face_event, in.face_input);
      if (!fs.handled) break;
      step.handled = true;
      step.face = fs;
      r.face(in.side) = fs.next;
      if (fs.robot_attached) {
        // Algorithm 2 lines 9-14 / Algorithm 4 lines 17-19: hand the new
        // child its information, tell the organism.
        step.child_side = in.side;
        if (single) {
          r.count += 1;
          step.to_child.info = info_for_child(r.count);
          if (def.variant == Variant::Hardened) step.attached_count = r.count;
        } else {
          step.to_child.sequence = handover(def, r.sequence, in.side);
        }
        step.propagate = true;
        step.propagate_except_side = in.side;
      }
      break;
    }
    case OrganismEvent::NewRobotAttached:
      if (single && def.variant == Variant::Hardened) {
        // Hardened: the copy carries the organism's new count, and a link
        // repeats it until it is acknowledged, so a copy may arrive twice,
        // or after a newer one. Only a count above this robot's own is news,
        // and only news is passed on (docs/protocol-variants.md).
        if (in.attached_count <= 0) break;  // a copy without a count is not a hardened one
        step.handled = true;
        if (in.attached_count <= r.count) break;
        r.count = in.attached_count;
        step.attached_count = r.count;
      } else {
        // Algorithm 2 lines 1-3: count it and pass it on.
        step.handled = true;
        if (single) r.count += 1;
      }
      step.propagate = true;
      if (in.from_parent) {
        step.propagate_except_parent = true;
      } else {
        step.propagate_except_side = in.side;
      }
      break;
    case OrganismEvent::InfoReceived:
      if (r.informed) break;
      step.handled = true;
      r.informed = true;
      if (single) {
        // Hardened: a newer MSG-NewRobotAttached may have overtaken a
        // repeated handover on the bus; the higher count is the organism's.
        const bool keep_newer = def.variant == Variant::Hardened && r.count > in.handover.info.count;
        r.count = keep_newer ? r.count : in.handover.info.count;
        r.id = id_from_info(def, plan, in.handover.info);
      } else {
        // Algorithm 4 lines 1-8: with its sequence the robot opens its faces at once.
        r.sequence = in.handover.sequence;
        r.branches = faces_to_open(r.sequence);
        step.opened = open_due_faces(def, plan, r);
      }
      break;
  }
  return step;
}

std::string describe(const OrganismRobot& r, Strategy strategy, const organisms::Tree* names) {
  std::string faces;
  for (Side side : organisms::kAllSides) {
    const Face& f = r.face(side);
    if (f.status == FaceStatus::Closed) continue;
    faces += fmt::format("{}{} {}{}", faces.empty() ? "" : ", ", organisms::side_name(side), to_string(f.status),
                         f.status == FaceStatus::Filled && f.beacon ? " (beacon on)" : "");
  }
  std::string data;
  if (!r.informed) {
    data = "no organism info";
  } else if (strategy == Strategy::SingleEntry) {
    const std::string id = r.id == organisms::kNoNode ? std::string("none")
                           : names && r.id < names->size() ? names->display_name(r.id)
                                                            : std::to_string(r.id);
    data = fmt::format("ID {}, count {}", id, r.count);
  } else {
    data = fmt::format("sequence '{}'", r.sequence);
  }
  return fmt::format("{} ({}{}{})", to_string(r.state()), faces, faces.empty() ? "" : "; ", data);
}

}  // namespace morphcheck::model
