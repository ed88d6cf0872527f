#pragma once
// The physical monitors of no-double-docking and no-overlap (docs/model-semantics.md, "Properties", on
// the concrete run), shared by the replay (replay_monitors.cpp) and by every
// `simulate` run (physical_monitor.cpp). They look at bodies, latches and
// welds only: where the exclusive world makes these properties true by
// construction, this is where they can still fail.
#include <string>
#include <vector>

#include "morphcheck/sim/protocol_controller.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {

/// A robot as the monitors see it: its name in reports, its body, its controller.
struct RobotView {
  std::string name;          // the replay: the trace's current name; simulate: "robot N" (its body)
  BodyId body = kNoBody;
  const ProtocolController* controller = nullptr;
  bool in_organism() const { return controller->robot().in_organism(); }
};

/// How deep two bodies' true outlines may interpenetrate before they
/// overlap: an eighth of a robot side (1 cm). Box2D's contacts are soft: a
/// robot driving into the organism presses up to 4 mm into it (measured,
/// docs/simulation.md "Physical monitors"); a rigid shell pressed deeper than
/// the docking unit's lateral tolerance (1 cm) into another would hold part
/// of its cell.
double overlap_tolerance_m(const SimDef& def);

/// One violation seen now: the bodies concerned (sorted) and what was seen.
struct PhysicalFinding {
  std::string property;      // no-double-docking or no-overlap
  std::vector<BodyId> bodies;
  std::string what;
  friend bool operator==(const PhysicalFinding&, const PhysicalFinding&) = default;
};

/// no-double-docking: two free bodies in one organism face's capture zone,
/// or one there while the face's lock holds another; two latches naming one
/// face; a robot locked at two faces.
std::vector<PhysicalFinding> double_dockings(const World& world, const std::vector<RobotView>& robots);

/// no-overlap: two bodies (robots, the socket) whose true outlines overlap
/// by more than overlap_tolerance_m.
std::vector<PhysicalFinding> overlaps(const World& world, const std::vector<RobotView>& robots);

}  // namespace morphcheck::sim
