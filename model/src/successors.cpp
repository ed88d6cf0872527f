// The transition relation of the abstract model. Each transition asks the
// protocol core what the robot or face does with one event; the step
// generators (free_robot_steps.cpp, face_steps.cpp) only decide which events
// the environment can offer in a state (physics, IR reach, message loss) and
// write the outcome back into a state vector.

#include "step_context.hpp"

namespace morphcheck::model {

StepContext::StepContext(const AbstractModel& model, const Decoded& decoded, std::uint64_t open_sites, SuccessorSink& sink)
    : m(model), d(decoded), open(open_sites), b(model, decoded, sink), def(model.protocol()),
      faults(model.instance().faults), paper(def.variant == Variant::Paper),
      sites(static_cast<int>(model.sites().size())), slots(model.free_slots()) {
  for (int i = 0; i < m.free_slots(); ++i) {
    const FreeRobot& f = m.free_robot(d.free_code[i]);
    if (!f.present || !has_site(f.robot) || f.locked || f.robot.state == SwarmState::Recover) continue;
    ++heading[f.site];
    if (f.robot.state != SwarmState::LocateBeacon) ++close[f.site];
    if (f.robot.state == SwarmState::Alignment) ++aligning[f.site];
  }
}

void AbstractModel::successors(const Decoded& d, std::uint64_t open, SuccessorSink& sink) const {
  if (complete(d) || off_target(d)) return;
  StepContext c(*this, d, open, sink);
  free_robot_steps(c);
  face_steps(c);
  recruitment_starts(c);
}

}  // namespace morphcheck::model
