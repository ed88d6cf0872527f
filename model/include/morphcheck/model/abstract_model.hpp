#pragma once
// The abstract model of docs/model-semantics.md, "The world": organism faces, free robots as a
// multiset (counter abstraction), IR messages in flight and the world, with
// every nondeterministic choice a transition. It holds no protocol rule of
// its own: each robot's local state is decoded from the global state, the
// protocol core (newcomer.hpp, organism_robot.hpp) takes the event the
// world offers, and its result is encoded back (local_states.cpp).

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "morphcheck/model/instance.hpp"
#include "morphcheck/model/label.hpp"
#include "morphcheck/model/organism_robot.hpp"
#include "morphcheck/model/robot.hpp"
#include "morphcheck/model/site_state.hpp"
#include "morphcheck/model/state_codec.hpp"
#include "morphcheck/model/strategy.hpp"
#include "morphcheck/organisms/grid.hpp"

namespace morphcheck::model {

inline constexpr int kMaxSites = 64;
/// Slots for free-robot codes: K (+1 for a dead body) for a concrete K; the
/// capped model of any K uses as many as its state vector holds, up to this.
inline constexpr int kMaxFreeSlots = 24;

/// An instance the model cannot represent (too large, bad parameters).
class ModelError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A face that some robot may open: the candidate sites are computed from
/// the protocol core, so a buggy protocol may open faces the target lacks.
struct Site {
  NodeId recruiter = organisms::kNoNode;
  Side side = Side::Back;
  NodeId child = organisms::kNoNode;   // the target node docking here; kNoNode: off-target
  organisms::SiteGeometry geometry;
};

/// A state with its fields unpacked for reading.
struct Decoded {
  StateWords words{};
  std::array<std::uint8_t, kMaxSites> site_code{};
  /// Per site, its record without the messages in flight to it (its face
  /// and child phase): the organism robots' local states are made of these.
  std::array<std::uint8_t, kMaxSites> site_core{};
  // Sorted, largest first; 0 = empty slot. Capped model (any K): a code
  // appears at most c times, and c times means "c or more robots".
  std::array<std::uint16_t, kMaxFreeSlots> free_code{};
  std::uint32_t out_of_sync = 0;  // single entry, bus-loss: robots that missed a MSG-NewRobotAttached
};

/// One event the protocol core handled within a step, for one robot, and
/// the robot's local state after it: what a robot facade must be fed to
/// replay the step (robot.hpp). Recorded only when a sink asks for it.
struct CoreInput {
  bool free_robot = false;         // a free robot (by its code before the step) or an organism robot (by node)
  std::uint16_t free_code = 0;
  NodeId node = organisms::kNoNode;
  RobotEvent event;
  std::string after;               // the robot's local state after the event, in the core's words
};

/// Receives the successors of a state.
class SuccessorSink {
 public:
  virtual ~SuccessorSink() = default;
  virtual void operator()(const std::uint64_t* words, Label label) = 0;
  /// True if the sink wants each successor's core inputs (traces); then
  /// `inputs` is called just before each operator().
  virtual bool wants_inputs() const { return false; }
  virtual void inputs(const std::vector<CoreInput>&) {}
};

struct StepContext;
struct OrganismFacts;

class AbstractModel {
 public:
  explicit AbstractModel(Instance instance);

  const Instance& instance() const { return instance_; }
  const ProtocolDef& protocol() const { return instance_.protocol; }
  const organisms::Layout& layout() const { return layout_; }
  const World& world() const { return world_; }
  /// A number no other model of this process has: per-thread memos are
  /// keyed by it, since a model built later may reuse a freed one's address.
  std::uint64_t serial() const { return serial_; }
  const std::vector<Site>& sites() const { return sites_; }
  /// The site where target node `node` docks, or -1 if no robot ever opens it.
  int site_of_node(NodeId node) const { return node_site_[node]; }
  /// Multiple entries: the sequence robot `node` holds once informed.
  const std::string& node_sequence(NodeId node) const { return node_sequence_[node]; }
  /// Single entry: the ID robot `node` takes once informed.
  NodeId node_identity(NodeId node) const { return node_identity_[node]; }
  /// Single entry: the count robot `node`'s recruiter hands it in the
  /// fault-free order (any other gives it another ID: ChildPhase::Misinformed).
  int node_handover_count(NodeId node) const { return node_handover_count_[node]; }
  const SingleEntryPlan& plan() const { return plan_; }

  int words() const { return codec_.words(); }
  int bits_used() const { return codec_.bits_used(); }
  /// The low bits of state word `word` that can be set.
  int word_bits(int word) const { return codec_.word_bits(word); }
  void initial_state(std::uint64_t* out) const;
  void decode(const std::uint64_t* words, Decoded& out) const;

  const SiteState& site(const Decoded& d, int s) const { return site_book_[d.site_code[s]]; }
  const FreeRobot& free_robot(std::uint16_t code) const { return free_book_[code]; }
  /// Slots for free robots: K, and one more for a dead body when `death` is
  /// on; the capped model (any K): the tokens its state vector holds.
  int free_slots() const { return capped_slots_ > 0 ? capped_slots_ : instance_.free_robots + (instance_.faults.death ? 1 : 0); }
  /// Any K: the cap c on each local state's count; 0 for a concrete K.
  int free_cap() const { return instance_.free_cap; }
  /// Writes the free-robot codes (free_slots() of them, sorted) into a state.
  void store_free_codes(std::uint64_t* words, const std::uint16_t* codes) const;
  /// Writes site s's code (site_code of its record) into a state.
  void store_site_code(std::uint64_t* words, int s, std::uint8_t code) const;
  /// The site robot `node` opens on `side`, or -1 if it never does.
  int face_site(NodeId node, Side side) const { return node_face_site_[node][static_cast<int>(side)]; }
  /// The organism robot at `node` as its controller knows itself (its
  /// faces, its data), decoded from d: what the protocol core is handed.
  OrganismRobot organism_robot(const Decoded& d, NodeId node, int organism_count) const;
  /// The record of free robot f after the core's step `next` for `event`
  /// at `site`: where the world puts its body (the one rule for spots).
  FreeRobot free_robot_after(const FreeRobot& f, const Newcomer& next, NewcomerEvent event, int site) const;
  /// Robot `node` is in organism mode: the seed, or a robot that has sensed its lock.
  bool in_organism(const Decoded& d, NodeId node) const;
  /// Codebook lookups (throw std::logic_error for a record outside the book).
  std::uint16_t free_code(const FreeRobot& f) const;
  std::uint8_t site_code(const SiteState& s) const;
  /// The site robot `recruiter` opens on `side`, or -1.
  int find_site(NodeId recruiter, Side side) const;
  /// Robots in the organism as the organism counts them (the seed included).
  int organism_count(const Decoded& d) const;
  /// Bit s set: site s is open by the grid rule, given the robots docked now
  /// (memoised per thread with the rest of the organism part's facts).
  std::uint64_t open_sites(const Decoded& d) const;
  /// Target node d has a robot docked (its site filled with a real robot).
  bool node_present(const Decoded& d, NodeId node) const;
  /// Mask of the target nodes with a robot docked (bit 0, the seed, always set).
  std::uint32_t present_nodes(const Decoded& d) const;
  /// Every target node has a robot docked (no more newcomers are needed).
  bool finished(const Decoded& d) const;
  /// Every target face filled and every robot informed.
  bool complete(const Decoded& d) const;
  /// The organism has left its target, and the model stops there: a robot
  /// locked at a face the target does not have, or (single entry) handed a
  /// count other than its node's (ChildPhase::Misinformed).
  bool off_target(const Decoded& d) const;

  /// The recruiting face's core step (face_step), looked up in a table
  /// built at construction for every face record, event and sensor input:
  /// the step is pure, and the search asks it millions of times.
  const FaceStep& tabulated_face_step(const Face& face, FaceEvent event, FaceInput input) const {
    return face_table_[face_table_index(face, event, input)];
  }

  /// The codebooks and the grid rule as tables, for engines that encode the
  /// model symbolically (checker/symbolic.hpp): site code -> record, free
  /// code -> record (code 0: an empty slot), the open-site mask for a set of
  /// docked target nodes.
  int site_codes() const { return static_cast<int>(site_book_.size()); }
  const SiteState& site_record(int code) const { return site_book_[static_cast<std::size_t>(code)]; }
  int free_codes() const { return static_cast<int>(free_book_.size()); }
  std::uint16_t flocking_code() const { return flocking_code_; }
  std::uint64_t open_sites_for(std::uint32_t docked_nodes) const { return geometric_open_sites(docked_nodes); }

  /// Calls sink once per transition enabled in d; `open` is open_sites(d).
  void successors(const Decoded& d, std::uint64_t open, SuccessorSink& sink) const;

 private:
  friend class SuccessorBuilder;
  friend class MirrorMap;  // mirror_map.hpp: writes a state's site fields in mirrored order
  // The step generators, one file each (model/src/).
  void free_robot_steps(StepContext& c) const;
  void face_steps(StepContext& c) const;
  /// The lock a face event started at site s: on whom it closes, whom it
  /// pushes, what the organism is told; `base` is the site record with the
  /// message that triggered it consumed.
  void lock_steps(StepContext& c, int s, const SiteState& base, FaceEvent ev, FaceInput in, const Label& label) const;
  /// A key that determines organism robot `node`'s local state in d (the
  /// per-thread memos of the core's answers use it).
  std::uint64_t robot_state_key(const Decoded& d, NodeId node, int count) const;
  /// The recruiter's core steps for that lock: the event heard, then the lock closing (memoised per thread).
  std::pair<OrganismStep, OrganismStep> lock_core_steps(const StepContext& c, int s, FaceEvent ev, FaceInput in) const;
  /// MSG-NewRobotAttached from `origin`, passed on as the core asks; the
  /// link into `cut` (if not kNoNode) loses its copy. Stores every robot's
  /// new count.
  void flood_new_robot(StepContext& c, NodeId origin, const OrganismStep& origin_step, NodeId cut) const;
  void recruitment_starts(StepContext& c) const;
  /// What d's organism part alone determines (model/src/organism_facts.hpp),
  /// memoised per thread (the reference holds until the thread's next call);
  /// the compute_ form works it out.
  const OrganismFacts& organism_facts(const Decoded& d) const;
  OrganismFacts compute_organism_facts(const Decoded& d) const;
  /// Throws if a robot's memory after a core step is not its node's (the
  /// model keeps IDs and sequences as a fixed function of the node).
  void check_node_memory(NodeId node, const OrganismRobot& after) const;
  /// Writes an organism robot's new local state back into the state being built.
  void store_organism_robot(StepContext& c, NodeId node, const OrganismRobot& before, const OrganismRobot& after) const;
  static std::size_t face_table_index(const Face& face, FaceEvent event, FaceInput input) {
    const std::size_t record = static_cast<std::size_t>(face.status) * 2 + face.beacon;
    return ((record * kFaceEvents + static_cast<std::size_t>(event)) * 2 + input.in_position) * 2 + input.from_grantee;
  }
  void build_face_table();
  /// The open-site rule worked out on the grid for one set of docked nodes.
  std::uint64_t geometric_open_sites(std::uint32_t occupied) const;
  void build_sites();
  void build_codebooks();
  bool valid_free_record(const FreeRobot& f) const;

  Instance instance_;
  std::uint64_t serial_;                           // unique per model in this process (keys per-thread memos)
  organisms::Layout layout_;
  SingleEntryPlan plan_;
  std::vector<Site> sites_;
  std::vector<int> node_site_;
  std::vector<std::string> node_sequence_;
  std::vector<NodeId> node_identity_;
  std::vector<int> node_handover_count_;          // single entry: the count a node's recruiter hands it
  std::vector<std::array<int, organisms::kSideCount>> node_face_site_;  // node, side -> candidate site or -1
  std::vector<SideList> node_branches_;            // multiple entries: the faces a node's sequence has branches for
  World world_;

  std::vector<SiteState> site_book_;               // code -> site state
  std::vector<std::uint8_t> site_index_;           // packed site state -> code; 0xff: not in the book
  std::vector<std::uint8_t> site_core_;            // code -> the code of its face and child phase (Decoded::site_core)
  std::vector<std::uint8_t> site_has_robot_;       // code -> 1: filled with a real robot
  std::vector<std::uint8_t> site_inert_;           // code -> 1: no face or bus step can start from it
  std::vector<std::uint32_t> site_child_bit_;      // site -> the bit of the node that docks there (0: none or not its site)
  std::vector<FreeRobot> free_book_;               // code -> free robot; code 0 = empty slot
  std::vector<std::uint16_t> free_index_;          // packed free robot -> code; 0xffff: not in the book
  std::uint32_t target_nodes_ = 0;                 // mask of the target's non-seed nodes

  std::vector<FaceStep> face_table_;               // face_table_index -> face_step of the model's protocol
  StateCodec codec_;
  std::vector<Field> site_fields_;
  std::vector<FieldGroup> free_groups_;            // the free robots' codes, mixed-radix numbers (one for a concrete K)
  int capped_slots_ = 0;                           // any K: free-robot slots; 0 for a concrete K
  std::vector<Field> sync_fields_;                 // single entry, bus-loss only
  std::uint16_t flocking_code_ = 0;
  std::uint16_t dead_away_code_ = 0;               // a dead body pushed out of the way (death fault)
};

}  // namespace morphcheck::model
