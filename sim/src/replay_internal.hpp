#pragma once
// The replay's parts, shared between its source files: the scene (where the
// trace's robots stand), the property monitors, and the divergence
// explanation. Not installed: replay.hpp is the interface.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/organisms/grid.hpp"
#include "morphcheck/sim/pose.hpp"
#include "morphcheck/sim/protocol_controller.hpp"
#include "morphcheck/sim/replay.hpp"
#include "morphcheck/sim/world.hpp"
#include "physical_checks.hpp"

namespace morphcheck::sim::replay_detail {

constexpr Face face_of(organisms::Side s) {
  switch (s) {
    case organisms::Side::Back: return Face::back;
    case organisms::Side::Left: return Face::left;
    case organisms::Side::Right: return Face::right;
  }
  return Face::back;
}

/// The organism's grid in the arena: the socket at the origin, the seed's
/// cell (0, 0) just south of it facing north, one cell a robot side.
class SceneGeometry {
 public:
  SceneGeometry(const organisms::Tree& tree, double cell_m);
  const organisms::Layout& layout() const { return layout_; }
  Pose socket_pose() const { return {0.0, 0.0, 0.0}; }
  Pose cell_pose(organisms::Cell c, organisms::Heading h) const;
  Pose node_pose(organisms::NodeId node) const;
  /// The centre of a site's face, heading along its outward normal.
  Pose face_pose(organisms::NodeId recruiter, organisms::Side side) const;
  /// A site's docking cell c(s) and approach cell a(s), in the arena.
  Pose docking_cell(organisms::NodeId recruiter, organisms::Side side) const;
  Pose approach_cell(organisms::NodeId recruiter, organisms::Side side) const;
  /// What stands on a site's approach cell among the docked robots: "the socket", "robot X", or "".
  std::string approach_blocker(organisms::NodeId recruiter, organisms::Side side,
                               const std::vector<std::string>& docked) const;
  double cell_m() const { return cell_m_; }
  const organisms::Tree& tree() const { return tree_; }

 private:
  const organisms::Tree& tree_;
  organisms::Layout layout_;
  double cell_m_;
};

/// Where the k-th free robot going for a site starts: in front of the face,
/// within its beacon's reach, turned towards it, clear of every cell the
/// organism will fill and of the robots already placed.
Pose free_robot_start(const SceneGeometry& g, organisms::NodeId recruiter, organisms::Side side, int k,
                      const std::vector<Pose>& placed, const ReplayPlacement& placement);

/// Watches one property of model.md §4 on the concrete run, from bodies,
/// welds, latches, beacons and the messages heard: never from the trace.
/// The liveness properties (no-deadlock, the lassos, always-assemblable)
/// are the engine's: they need the protocol's progress and the trace's cycle.
class PropertyMonitor {
 public:
  PropertyMonitor(std::string property, const SceneGeometry& g, double period_s);
  /// A safety property of §4 (a physical monitor here)?
  bool safety() const;
  /// After each World::step: the violation, in words, if the property fails now.
  std::optional<std::string> check(const World& world, const std::vector<RobotView>& robots);

 private:
  std::optional<std::string> lock_on_sender(const World& world, const std::vector<RobotView>& robots);
  std::optional<std::string> shape(const World& world, const std::vector<RobotView>& robots) const;
  std::optional<std::string> beacons(const World& world, const std::vector<RobotView>& robots);
  std::string name_of(const std::vector<RobotView>& robots, BodyId b) const;

  std::string property_;
  const SceneGeometry& geo_;
  double period_s_;
  struct FaceWatch {
    BodyId body = kNoBody;
    Face face = Face::back;
    LatchState last = LatchState::open;
    BodyId docking_ready_from = kNoBody;
    int lit_filled_steps = 0;   // beacon-discipline: control steps the beacon has been lit on a filled face
  };
  FaceWatch& watch(BodyId body, Face f, const World& world);
  std::vector<FaceWatch> faces_;
};

/// The organism's shape as the welds make it: from the robot locked onto
/// the socket (the seed, node 0), each robot locked on a face is its
/// parent's child on that side. `wrong` says where the welds leave the
/// target (a robot on a face the shape has no child at, or not at its
/// node's cell and heading).
struct WeldedShape {
  std::vector<std::pair<BodyId, organisms::NodeId>> nodes;
  std::optional<std::string> wrong;
  std::optional<organisms::NodeId> node_of(BodyId b) const;
};
WeldedShape welded_shape(const World& world, const SceneGeometry& g);

/// Why the concrete run left the trace at an expected input: what the
/// physics did and the world rule the divergence points at.
struct Explanation {
  std::string physics;
  std::string rule;
};
Explanation explain(const World& world, const SceneGeometry& g, const ReplayScenario& scenario,
                    const std::vector<RobotView>& robots, const ReplayStep& step, const ReplayInput& expected,
                    BodyId robot, const std::string& observed);

/// The rules of model.md §3 (and the open-site rule of §1), in the words reports use.
namespace rule {
inline constexpr const char* kOcclusion =
    "occlusion (model.md §3): while a robot holds the docking position c(s), no other robot sees the beacon of s "
    "or can become aligned at s";
inline constexpr const char* kBlocking =
    "blocking (model.md §3): a free robot standing in c(s') or a(s') of another site blocks s'";
inline constexpr const char* kOneBody =
    "one body per cell (model.md §3): only one body can hold the docking position c(s)";
inline constexpr const char* kStalledKeepsCell =
    "a stalled robot keeps its cell (model.md §3) until it has recovered";
inline constexpr const char* kPushing =
    "pushing (model.md §3): a lock into a cell where a free robot stands pushes it out (it stalls)";
inline constexpr const char* kOpenSite =
    "the open-site rule (model.md §1): a site whose approach cell is taken stays closed";
inline constexpr const char* kJostling =
    "jostling (the model's option, not a rule of model.md §3): a competitor at one face stalls the robot there; in "
    "Box2D a robot in Docking stands flush against the face and only a body that pushes it stalls it";
inline constexpr const char* kTimerRace =
    "none of model.md §3: the model lets a lock close at any time before the recruiter's T_i (15 s) runs out; in "
    "Box2D a newcomer squaring up and creeping in takes about 12 s from the beacon to the docking position, and the "
    "lock 2 s more, so T_i can run out first (the timing is the simulation's calibration, not a world rule)";
inline constexpr const char* kGiveUp =
    "none of model.md §3: the model's Docking has no give-up; our controller gives a docking whose lock has not "
    "started up after 10 s (as `simulate` runs it; the replay tries the trace again with it off, a named setting)";
inline constexpr const char* kInFlight =
    "none of model.md §3: the abstract channel keeps a one-shot message in flight for as long as a run needs; IR "
    "delivers it within one control period (0.1 s)";
inline constexpr const char* kBusInFlight =
    "none of model.md §3: the abstract bus keeps the organism information in flight for as long as a run needs; the "
    "bus delivers it at the next control period";
inline constexpr const char* kStallInDocking =
    "none of model.md §3: the model lets a robot stall at any time; in Box2D a robot pressed flush in Docking has its "
    "wheels held still, so its stall detector (3 s of stuck wheels) does not fire before the lock (2 s) closes";
inline constexpr const char* kRecruitmentGone =
    "none of model.md §3: the model offers a robot in LocateBeacon `recruitment-gone` (table 2, #2: \"collision, or no "
    "docking message received\") at any time; physics needs the recruitment to stop, or a collision";
inline constexpr const char* kLockOnBody =
    "none of model.md §3: the model lets a lock close on an empty docking position (a one-shot message in "
    "flight); physics closes a lock only on a body within the docking tolerance";
}  // namespace rule

}  // namespace morphcheck::sim::replay_detail
