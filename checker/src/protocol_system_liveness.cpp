// What the liveness engine needs from the abstract model: the goal, the
// fairness classes and the docking rounds. The only file of the liveness
// work that knows the model's labels and states, so a change of the model
// touches this file alone.

#include "morphcheck/checker/protocol_system.hpp"

namespace morphcheck::checker {

bool ProtocolSystem::is_goal(const std::uint64_t* state) const {
  model::Decoded d;
  model_.decode(state, d);
  return model_.complete(d);
}

// Fairness ranges over the robots' own protocol steps and the channels'
// deliveries, never over faults (docs/checker.md, "Liveness"). One class per
// process and kind of step: an organism robot's face (node, site) or a free
// robot (its local-state code: free robots are anonymous in the counter
// abstraction, so "a robot in this local state" stands for the robot), and
// the kind of step. A step that is only a fault (a stall, a death, a copy
// lost or ignored, the organism info lost, a lock that fails, a robot giving
// up because every MSG-Recruitment was lost) is in no class: fairness never
// owes it, so no fair run is made to stall, die or lose, and taking it serves
// nothing, so losing or failing for ever while the delivery stays enabled is
// not fair. A robot's step whose message the environment loses or also
// carries to a neighbouring face (a one-shot lost, crosstalk, MSG-NewRobotAttached
// lost on one link) is still that robot's step: its fault-free twin is enabled
// alongside it, so owing the class never forces the fault.
std::uint32_t ProtocolSystem::fairness_class(std::uint64_t label) const {
  const model::Label l = model::Label::unpack(label);
  if (model::is_fault_step(l)) return kUnconstrained;
  return (static_cast<std::uint32_t>(l.kind) << 24) | (static_cast<std::uint32_t>(l.site) << 16) | l.actor;
}

// A parallel docking round ends with a docking step (a lock closing on a
// real robot) after which no other free robot is still aligning with or
// docking at another unfilled site: robots whose approaches overlap dock in
// the same round. So with
// K = 1 every docking is a round of its own, and single entry (one site at a
// time) always takes n - 1 rounds.
std::uint32_t ProtocolSystem::round_weight(const std::uint64_t* /*source*/, std::uint64_t label,
                                           const std::uint64_t* target) const {
  const model::Label l = model::Label::unpack(label);
  if (l.kind != model::StepKind::ReceiveDockingReady || !l.lock_closed || l.phantom) return 0;
  model::Decoded d;
  model_.decode(target, d);
  for (int k = 0; k < model_.free_slots(); ++k) {
    if (d.free_code[k] == 0) continue;
    const model::FreeRobot& f = model_.free_robot(d.free_code[k]);
    const bool approaching = f.robot.state == model::SwarmState::Alignment || f.robot.state == model::SwarmState::Docking;
    // A robot still approaching the site that just filled has lost the race:
    // only an approach to another unfilled site continues the round.
    if (approaching && !f.locked && f.site != l.site &&
        model_.site(d, f.site).face.status != model::FaceStatus::Filled) {
      return 0;
    }
  }
  return 1;
}

}  // namespace morphcheck::checker
