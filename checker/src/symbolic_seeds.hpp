#pragma once
// Seeds for the Z3 engine's Houdini (symbolic_invariant.cpp) and its
// strengthening (symbolic_strengthen.cpp): states the explicit model
// reaches at small K, as the symbolic encoding sees them (symbolic_seeds.cpp
// says how they are chosen).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "morphcheck/checker/symbolic.hpp"

namespace morphcheck::model {
class AbstractModel;
struct Decoded;
}  // namespace morphcheck::model

namespace morphcheck::checker {

/// Distinct symbolic states, packed: per state its sites' codes, then its
/// free robots' codes in increasing order (0 for an empty slot), 16 bits
/// each. A symbolic state counts robots per free code, and a seed has at
/// most max_k + 1 robots, so almost all of its counters are 0: on organism 2
/// (12 sites, 134 codes) a seed takes 32 bytes here where the dense form
/// took about 600, and the millions of seeds an organism needs fit in a few
/// hundred megabytes.
class SeedStates {
 public:
  SeedStates() = default;
  /// `counters`: the dense form's counters (free codes 1 .. counters);
  /// `robots`: the most free robots a seed has.
  SeedStates(int sites, int counters, int robots);

  std::size_t size() const { return width_ == 0 ? 0 : rows_.size() / width_; }
  bool empty() const { return size() == 0; }

  /// Seed i in the dense form.
  void get(std::size_t i, SymbolicState& out) const;
  /// f(const SymbolicState&) for every seed, in increasing order.
  template <class F>
  void for_each(F&& f) const {
    SymbolicState s;
    for (std::size_t i = 0; i < size(); ++i) {
      get(i, s);
      f(static_cast<const SymbolicState&>(s));
    }
  }

  /// Adds a decoded explicit state with `free_slots` robot slots
  /// (duplicates are removed by finish()).
  void add(const model::Decoded& d, int free_slots);
  /// Sorts the seeds and removes duplicates; call once after the last add.
  void finish();
  /// When one more row outgrows the table's buffer: the bytes of its next
  /// buffer and of finish()'s sort order and copy of the rows at that
  /// capacity; else 0 (what the last growth was checked for still holds).
  std::size_t bytes_to_add_and_finish() const;

 private:
  std::size_t width_ = 0;
  int sites_ = 0, counters_ = 0;
  std::vector<std::uint16_t> rows_;
};

/// Reachable states of the explicit model at K = 1 .. max_k, an equal share
/// of `max_states` expanded states per K, whole or as a beam. `stop` (may be
/// null), once set, ends the exploration with the states so far (all
/// reachable, so still seeds). `max_memory_bytes` (0: none) is the run's
/// memory limit: the exploration takes at most half of what is left of it
/// (symbolic_seeds.cpp) and ends with the states so far when that is spent.
SeedStates explicit_seeds(const model::AbstractModel& m, int max_k, std::size_t max_states,
                          const std::atomic<bool>* stop = nullptr, std::size_t max_memory_bytes = 0);

}  // namespace morphcheck::checker
