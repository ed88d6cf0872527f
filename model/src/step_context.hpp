#pragma once
// Internal to the model library: what the step generators share while they
// build the successors of one state.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <new>
#include <type_traits>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/model/model_limitation.hpp"
#include "organism_facts.hpp"

namespace morphcheck::model {

/// Builds one successor at a time from a decoded state.
class SuccessorBuilder {
 public:
  SuccessorBuilder(const AbstractModel& m, const Decoded& d, SuccessorSink& sink)
      : m_(m), d_(d), sink_(sink), recording_(sink.wants_inputs()) {}

  void begin() {
    words_ = d_.words;
    std::copy(d_.free_code.begin(), d_.free_code.end(), free_.begin());
    std::fill(free_.begin() + kMaxFreeSlots, free_.end(), std::uint16_t{0});
    sync_ = d_.out_of_sync;
    free_touched_ = false;
    actor_ = -1;
    inputs_.clear();
  }
  /// The free robot (by its slot) whose step this is: in the capped model
  /// of any K, the others of its local state may be c - 1 or still "c or
  /// more" after it leaves (emit_capped).
  void set_actor(int slot) { actor_ = slot; }
  /// Whether core inputs are being recorded (only for traces: the text is costly).
  bool recording() const { return recording_; }
  void note_free(std::uint16_t code, const RobotEvent& e, std::string after) {
    inputs_.push_back(CoreInput{true, code, organisms::kNoNode, e, std::move(after)});
  }
  void note_organism(NodeId node, const RobotEvent& e, std::string after) {
    inputs_.push_back(CoreInput{false, 0, node, e, std::move(after)});
  }
  void set_site(int s, const SiteState& st) { set_site_code(s, m_.site_code(st)); }
  void set_site_code(int s, std::uint8_t code) { StateCodec::set(words_.data(), m_.site_fields_[s], code); }
  void set_free(int slot, const FreeRobot& f) { free_[slot] = m_.free_code(f); free_touched_ = true; }
  void set_free_code(int slot, std::uint16_t code) { free_[slot] = code; free_touched_ = true; }
  void clear_free(int slot) { free_[slot] = 0; free_touched_ = true; }
  void add_free(std::uint16_t code) {
    free_touched_ = true;
    // The capped model may hold a token more than its slots until emit
    // clips the counts (kFreeWork).
    const int k_end = m_.free_cap() > 0 ? kFreeWork : m_.free_slots();
    for (int k = 0; k < k_end; ++k) {
      if (free_[k] == 0) { free_[k] = code; return; }
    }
  }
  void set_out_of_sync(NodeId node, bool lagging) {
    if (lagging) sync_ |= 1u << node; else sync_ &= ~(1u << node);
  }
  /// The site record being built (for steps that change a site twice).
  SiteState site(int s) const {
    return m_.site_book_[StateCodec::get(words_.data(), m_.site_fields_[static_cast<std::size_t>(s)])];
  }
  void emit(const Label& label) {
    if (free_touched_ && m_.free_cap() > 0) {
      emit_capped(label);
      return;
    }
    if (free_touched_) {
      // Keep the multiset canonical: codes sorted, largest first.
      const int k = m_.free_slots();
      for (int i = 1; i < k; ++i) {  // insertion sort: at most nine slots
        const std::uint16_t v = free_[i];
        int j = i;
        for (; j > 0 && free_[j - 1] < v; --j) free_[j] = free_[j - 1];
        free_[j] = v;
      }
      m_.store_free_codes(words_.data(), free_.data());
    }
    write_sync();
    if (recording_) sink_.inputs(inputs_);
    sink_(words_.data(), label);
  }
  /// A step that changes nothing (a lost copy of a retransmitted message).
  void emit_unchanged(const Label& label) {
    begin();
    if (recording_) sink_.inputs(inputs_);
    sink_(words_.data(), label);
  }

 private:
  // Room for the slots and the tokens a step may add before emit_capped clips them.
  static constexpr int kFreeWork = kMaxFreeSlots + 2;
  using FreeWork = std::array<std::uint16_t, kFreeWork>;

  void write_sync() {
    if (sync_ != d_.out_of_sync) {
      for (std::size_t i = 0; i < m_.sync_fields_.size(); ++i) {
        StateCodec::set(words_.data(), m_.sync_fields_[i], (sync_ >> i) & 1u);
      }
    }
  }

  /// The capped model's abstraction of a multiset: codes sorted, largest
  /// first, each clipped to c copies ("c or more" absorbs arrivals).
  void normalise_capped(FreeWork& codes) const {
    std::sort(codes.begin(), codes.end(), std::greater<>());
    const int cap = m_.free_cap();
    int out = 0;
    for (int i = 0; i < kFreeWork && codes[i] != 0; ++i) {
      if (out >= cap && codes[out - cap] == codes[i]) continue;  // already c copies of this code
      codes[out++] = codes[i];
    }
    if (out > m_.free_slots()) {
      throw ModelLimitation(fmt::format("the capped model of any K needs more than {} free-robot tokens (cap {}) in one state",
                                        m_.free_slots(), cap));
    }
    std::fill(codes.begin() + out, codes.end(), std::uint16_t{0});
  }

  /// Emits the built successor of the capped model and, when the actor came
  /// from a local state holding "c or more" robots, the successor in which
  /// that state (or wherever the step sent the actor's companions) still
  /// holds c or more: the abstract step covers every concrete count.
  void emit_capped(const Label& label) {
    write_sync();
    FreeWork built = free_;
    std::optional<FreeWork> also;
    if (actor_ >= 0) {
      const std::uint16_t x = d_.free_code[actor_];
      int copies = 0;
      std::uint16_t rest = 0;  // what the actor's companions became (all alike: one record, one fate)
      for (int i = 0; i < m_.free_slots(); ++i) {
        if (d_.free_code[i] != x) continue;
        ++copies;
        if (i == actor_) continue;
        if (rest != 0 && free_[i] != rest) throw std::logic_error("robots in one local state took different steps");
        rest = free_[i];
      }
      if (copies >= m_.free_cap()) {
        if (rest == 0) throw std::logic_error("a saturated local state lost every copy in a one-robot step");
        FreeWork more = free_;
        more[kFreeWork - 1] = rest;  // one more companion: the free slots end in zeros before sorting
        normalise_capped(more);
        also = more;
      }
    }
    normalise_capped(built);
    if (also && *also == built) also.reset();
    m_.store_free_codes(words_.data(), built.data());
    if (recording_) sink_.inputs(inputs_);
    sink_(words_.data(), label);
    if (also) {
      m_.store_free_codes(words_.data(), also->data());
      if (recording_) sink_.inputs(inputs_);
      sink_(words_.data(), label);
    }
  }

  const AbstractModel& m_;
  const Decoded& d_;
  SuccessorSink& sink_;
  StateWords words_{};
  FreeWork free_{};
  std::uint32_t sync_ = 0;
  int actor_ = -1;
  bool free_touched_ = false;
  bool recording_ = false;
  std::vector<CoreInput> inputs_;
};

static_assert(std::is_trivially_destructible_v<OrganismRobot>);

/// One state being expanded: its decoded form, which sites are open, who
/// is near each face, and which sites free bodies obstruct.
struct StepContext {
  StepContext(const AbstractModel& model, const Decoded& decoded, const OrganismFacts& organism, std::uint64_t open_sites,
              SuccessorSink& sink);

  const AbstractModel& m;
  const Decoded& d;
  OrganismFacts facts;  // what the organism part determines (a copy: the memo may be overwritten meanwhile)
  std::uint64_t open;
  SuccessorBuilder b;
  const ProtocolDef& def;
  const FaultSet& faults;
  const World& world;
  bool paper;
  int sites;       // candidate sites
  int slots;       // free-robot slots
  int count;       // robots in the organism, as it counts them
  std::uint64_t obstructed = 0;            // sites where a free body covers the beacon or blocks the way
  std::uint64_t latched = 0;               // sites whose lock holds a robot that has not noticed yet
  bool anyone_dead = false;                // death strikes at most once a run
  // Per site, counted over at most nine free robots (bytes, so that setting
  // up a state's context stays cheap).
  std::array<std::uint8_t, kMaxSites> heading{};    // live robots heading for the face (LocateBeacon, Alignment, Docking)
  std::array<std::uint8_t, kMaxSites> close{};      // live robots close enough to jostle (Alignment, Docking)
  std::array<std::uint8_t, kMaxSites> aligning{};   // live robots in Alignment
  std::array<bool, kMaxSites> grantee{};            // hardened: a live granted robot aligns or docks there
  std::array<std::int8_t, kMaxSites> pose_slot{};   // the slot of the body in docking pose at the site, or -1

  bool is_open(int s) const { return ((open >> s) & 1u) != 0; }
  bool is_obstructed(int s) const { return ((obstructed >> s) & 1u) != 0; }
  /// A robot aligning at s may stall: by the `stall` fault, or jostled by
  /// another live robot aligning or docking there (bodies that share the
  /// approach cell push each other; `--no-jostling` turns it off).
  bool may_stall_aligning(int s) const { return faults.stall || (m.instance().jostling && close[s] >= 2); }
  /// A robot in Docking at s may stall only by the `stall` fault, or, with
  /// the `jostle` fault, knocked out of the docking position by a competitor
  /// there: it stands flush against the face, out of the others' way.
  bool may_stall_docking(int s) const { return faults.stall || (faults.jostle && close[s] >= 2); }
  /// A robot in Docking at s, no latch closed on it, may give up docking
  /// (the controller's timer, docking_give_up.hpp).
  bool may_give_up_docking(const SiteState& st) const {
    return model::may_give_up_docking(def, faults, m.instance().docking_give_up, st);
  }
  /// The recruiting neighbour faces a crosstalk copy of a message to s can reach.
  SideList crosstalk_faces(int s) const;
  /// The core's input for one event on site s's face, and the recruiter's step for it.
  OrganismInput face_input(int s, FaceEvent ev, FaceInput in) const;
  OrganismStep face_event(int s, FaceEvent ev, FaceInput in = {}) const {
    return organism_step(def, m.plan(), robot(m.sites()[static_cast<std::size_t>(s)].recruiter), face_input(s, ev, in));
  }
  /// Records that event for a trace (no-op while searching).
  void note_face(int s, FaceEvent ev, FaceInput in, const OrganismStep& step) {
    note_robot(m.sites()[static_cast<std::size_t>(s)].recruiter, face_input(s, ev, in), step);
  }
  /// Records an organism robot's core event and the state it led to, for a
  /// trace (no-op while searching: the description is costly).
  void note_robot(NodeId node, const OrganismInput& in, const OrganismStep& step, std::string sequence = {}) {
    if (b.recording()) b.note_organism(node, RobotEvent::of(in, std::move(sequence)), describe(step.next, def.strategy, &m.instance().target));
  }
  /// AbstractModel::in_organism, from what the context already knows.
  bool in_organism(NodeId node) const {
    if (node == organisms::Tree::root()) return true;
    const int s = m.site_of_node(node);
    return s >= 0 && m.node_present(d, node) && !((latched >> s) & 1u);
  }
  /// The organism robot at `node` as the core sees it in this state
  /// (decoded once per state and node).
  const OrganismRobot& robot(NodeId node) const {
    OrganismRobot* slot = reinterpret_cast<OrganismRobot*>(robots_) + node;
    if (!((decoded_robots_ >> node) & 1u)) {
      new (slot) OrganismRobot(m.organism_robot(d, node, count));
      decoded_robots_ |= 1u << node;
    }
    return *slot;
  }

 private:
  // Uninitialised storage: a state touches only the few robots it asks
  // about, and zeroing 32 records per state would cost more than decoding.
  // (OrganismRobot is trivially destructible.)
  mutable std::uint32_t decoded_robots_ = 0;
  alignas(OrganismRobot) mutable std::byte robots_[32 * sizeof(OrganismRobot)];
};

}  // namespace morphcheck::model
