// The transition relation of the abstract model. The step generators
// (free_robot_steps.cpp, face_steps.cpp, organism_steps.cpp) decide which
// events the world and the faults offer in a state; every outcome is the
// protocol core's (newcomer_step, organism_step).

#include "step_context.hpp"

namespace morphcheck::model {

StepContext::StepContext(const AbstractModel& model, const Decoded& decoded, const OrganismFacts& organism,
                         std::uint64_t open_sites, SuccessorSink& sink)
    : m(model), d(decoded), facts(organism), open(open_sites), b(model, decoded, sink), def(model.protocol()),
      faults(model.instance().faults), world(model.world()), paper(def.variant == Variant::Paper),
      sites(static_cast<int>(model.sites().size())), slots(model.free_slots()), count(organism.count) {
  pose_slot.fill(-1);
  for (int i = 0; i < slots; ++i) {
    const FreeRobot& f = m.free_robot(d.free_code[i]);
    if (!f.present) continue;
    anyone_dead = anyone_dead || f.dead;
    obstructed |= world.obstructs(f.site, f.spot, f.dead);
    if (in_docking_pose(f) && pose_slot[f.site] < 0) pose_slot[f.site] = static_cast<std::int8_t>(i);
    if (f.locked) latched |= std::uint64_t{1} << f.site;
    if (f.dead || f.locked || !has_site(f) || f.robot.state == SwarmState::Recover) continue;
    ++heading[f.site];
    if (f.robot.state != SwarmState::LocateBeacon) ++close[f.site];
    if (f.robot.state == SwarmState::Alignment) ++aligning[f.site];
    if (f.robot.granted) grantee[f.site] = true;
  }
}

SideList StepContext::crosstalk_faces(int s) const {
  SideList out;
  if (!faults.crosstalk) return out;
  const Site& site = m.sites()[static_cast<std::size_t>(s)];
  // Back neighbours left and right; left and right neighbour back (and the
  // front, which is the parent link and never recruits).
  for (Side side : organisms::kAllSides) {
    if (side == site.side || (side != Side::Back && site.side != Side::Back)) continue;
    const int t = m.face_site(site.recruiter, side);
    if (t >= 0 && recruiting(m.site(d, t).face)) out.push_back(side);
  }
  return out;
}

OrganismInput StepContext::face_input(int s, FaceEvent ev, FaceInput in) const {
  OrganismInput input;
  input.event = OrganismEvent::Face;
  input.side = m.sites()[static_cast<std::size_t>(s)].side;
  input.face_event = ev;
  input.face_input = in;
  return input;
}

void AbstractModel::successors(const Decoded& d, std::uint64_t open, SuccessorSink& sink) const {
  const OrganismFacts facts = organism_facts(d);
  if (facts.complete || facts.off_target) return;
  StepContext c(*this, d, facts, open, sink);
  free_robot_steps(c);
  face_steps(c);
  recruitment_starts(c);
}

}  // namespace morphcheck::model
