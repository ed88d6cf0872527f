#pragma once
// Internal to the model library: what the step generators share while they
// build the successors of one state.

#include <array>

#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::model {

/// Builds one successor at a time from a decoded state.
class SuccessorBuilder {
 public:
  SuccessorBuilder(const AbstractModel& m, const Decoded& d, SuccessorSink& sink) : m_(m), d_(d), sink_(sink) {}

  void begin() {
    words_ = d_.words;
    free_ = d_.free_code;
    sync_ = d_.out_of_sync;
    free_touched_ = false;
  }
  void set_site(int s, const SiteState& st) { StateCodec::set(words_.data(), m_.site_fields_[s], m_.site_code(st)); }
  void set_free(int slot, const FreeRobot& f) { free_[slot] = m_.free_code(f); free_touched_ = true; }
  void clear_free(int slot) { free_[slot] = 0; free_touched_ = true; }
  void add_free(const FreeRobot& f) {
    free_touched_ = true;
    for (int k = 0; k < m_.free_slots(); ++k) {
      if (free_[k] == 0) { free_[k] = m_.free_code(f); return; }
    }
  }
  void mark_out_of_sync(NodeId node) { sync_ |= 1u << node; }
  void emit(const Label& label) {
    if (free_touched_) {
      // Keep the multiset canonical: codes sorted, largest first.
      const int k = m_.free_slots();
      for (int i = 1; i < k; ++i) {  // insertion sort: K is at most 8
        const std::uint16_t v = free_[i];
        int j = i;
        for (; j > 0 && free_[j - 1] < v; --j) free_[j] = free_[j - 1];
        free_[j] = v;
      }
      for (int i = 0; i < k; ++i) StateCodec::set(words_.data(), m_.free_fields_[i], free_[i]);
    }
    if (sync_ != d_.out_of_sync) {
      for (std::size_t i = 0; i < m_.sync_fields_.size(); ++i) {
        StateCodec::set(words_.data(), m_.sync_fields_[i], (sync_ >> i) & 1u);
      }
    }
    sink_(words_.data(), label);
  }

 private:
  const AbstractModel& m_;
  const Decoded& d_;
  SuccessorSink& sink_;
  StateWords words_{};
  std::array<std::uint16_t, kMaxFreeRobots> free_{};
  std::uint32_t sync_ = 0;
  bool free_touched_ = false;
};

/// One state being expanded: its decoded form, which sites are open, and
/// who is near each face (robots heading for it, and robots close enough to
/// jostle: aligning or docking). Physical exclusion shows as stalls.
struct StepContext {
  StepContext(const AbstractModel& model, const Decoded& decoded, std::uint64_t open_sites, SuccessorSink& sink);

  const AbstractModel& m;
  const Decoded& d;
  std::uint64_t open;
  SuccessorBuilder b;
  const ProtocolDef& def;
  const FaultSet& faults;
  bool paper;
  int sites;   // candidate sites
  int slots;   // free-robot slots (K)
  std::array<int, kMaxSites> heading{};
  std::array<int, kMaxSites> close{};
  std::array<int, kMaxSites> aligning{};

  bool is_open(int s) const { return ((open >> s) & 1u) != 0; }
  bool may_stall(int s) const { return faults.stall || (m.instance().jostling && close[s] >= 2); }
};

}  // namespace morphcheck::model
