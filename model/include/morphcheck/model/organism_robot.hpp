#pragma once
// A robot in organism mode (InOrganism and Recruitment of Fig. 4): its three
// recruiting faces, what it knows of the organism, and the strategy's rules
// (Algorithms 2 and 4). One deterministic step per event, like the free
// robot's controller; the abstract model and the robot facade both call it.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "morphcheck/model/recruiter.hpp"
#include "morphcheck/model/strategy.hpp"

namespace morphcheck::model {

enum class OrganismState : std::uint8_t { InOrganism, Recruitment };
std::string_view to_string(OrganismState s);

/// An organism robot's memory. The sequence is a view: the abstract model
/// points it into its per-node table, the facade into the robot's own copy.
struct OrganismRobot {
  std::array<Face, organisms::kSideCount> faces{};  // back, left, right (the front is the parent link)
  bool informed = false;        // it has received its organism information
  NodeId id = organisms::kNoNode;  // single entry: its ID, from the count it was handed
  int count = 0;                // single entry: num_robots_inorganism
  std::string_view sequence;    // multiple entries: its sub-sequence
  SideList branches;            // multiple entries: the faces its sequence has branches for

  const Face& face(Side s) const { return faces[static_cast<int>(s)]; }
  Face& face(Side s) { return faces[static_cast<int>(s)]; }
  OrganismState state() const;
};

enum class OrganismEvent : std::uint8_t {
  Decide,            // InOrganism: is recruitment required now? (table 2, #9; Algorithm 2 line 5)
  Face,              // an event on one face (FaceEvent), with its sensor input
  NewRobotAttached,  // MSG-NewRobotAttached over the bus, on face `from`
  InfoReceived,      // the organism information, on the front face after docking
};

/// What the organism robot is handed: single entry the organism index and
/// count, multiple entries the branch sequence.
struct Handover {
  OrganismInfo info;          // single entry
  std::string_view sequence;  // multiple entries
};

struct OrganismInput {
  OrganismEvent event = OrganismEvent::Decide;
  Side side = Side::Back;     // Face: which face; NewRobotAttached: the face it came in on
  bool from_parent = false;   // NewRobotAttached: it came in on the front face
  /// NewRobotAttached, hardened single entry: the organism's count that the
  /// copy carries (the sender's count once the new robot is in). The paper's
  /// MSG-NewRobotAttached is a bare token and carries none (0).
  int attached_count = 0;
  FaceEvent face_event = FaceEvent::Open;
  FaceInput face_input;
  Handover handover;          // InfoReceived
};

struct OrganismStep {
  bool handled = false;
  OrganismRobot next;
  FaceStep face;              // Face events: the face's own outputs (try_lock, grant, ack_release)
  SideList opened;            // faces that started recruiting in this step
  /// MSG-NewRobotAttached goes to every docked neighbour but the one named
  /// (a new child, or the face it came in on).
  bool propagate = false;
  std::optional<Side> propagate_except_side;
  bool propagate_except_parent = false;
  /// Hardened single entry: the count each copy carries (see OrganismInput).
  int attached_count = 0;
  /// The lock closed: this is handed to the new child on `child_side`.
  std::optional<Side> child_side;
  Handover to_child;
};

/// The seed as it starts (Flocking -> InOrganism, table 2 #13): it holds
/// the whole shape, and counts itself.
OrganismRobot seed_robot(const ProtocolDef& def, const SingleEntryPlan& plan, std::string_view sequence);
/// A robot that has just docked: organism mode, nothing known yet.
inline OrganismRobot newly_docked_robot() { return OrganismRobot{}; }

OrganismStep organism_step(const ProtocolDef& def, const SingleEntryPlan& plan, const OrganismRobot& robot,
                           const OrganismInput& input);

/// "Recruitment (back broadcasting; ID 2, count 1)", "InOrganism (no organism
/// info)"; IDs by the target's node names when `names` is given.
std::string describe(const OrganismRobot& robot, Strategy strategy, const organisms::Tree* names = nullptr);

}  // namespace morphcheck::model
