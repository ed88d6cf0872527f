#include "counterexample.hpp"
#include "collect_successors.hpp"
#include "reduction.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace morphcheck::checker::detail {

namespace {

/// The replay of levels 0..max_depth; `Level` holds a level number up to it
/// (with the reduction: one a slot, the narrowest type that fits).
template <class Level>
std::vector<Counterexample> replay(const TransitionSystem& system, const StateStore& store,
                                   const std::vector<ViolationSite>& sites, bool reduction, std::uint32_t max_depth) {
  const int w = system.words();
  const auto uw = static_cast<std::size_t>(w);

  // Replay the search: levels[k] holds the states at BFS depth k, in the
  // order the search met them. With the partial-order reduction, each state
  // is expanded as the search expanded it: the proviso asks the states of
  // levels 0..k, as the search's store held them (reduction.hpp).
  // Without it one bit a slot is enough: the replay runs after the search,
  // outside the memory budget, so it must stay small next to the store
  // (with it, four bytes a slot took por to 110% of --max-memory: issue 27).
  using Visited = LevelVisited<Level>;
  std::vector<Level> level_of(reduction ? store.total_slots() : 0, Visited::kUnseen);
  std::vector<bool> seen(reduction ? 0 : store.total_slots(), false);
  auto is_seen = [&](std::size_t slot) { return reduction ? level_of[slot] != Visited::kUnseen : bool(seen[slot]); };
  auto mark = [&](std::size_t slot, std::uint32_t level) {
    if (reduction) level_of[slot] = static_cast<Level>(level); else seen[slot] = true;
  };
  std::vector<std::vector<std::uint64_t>> levels(1);
  levels[0].resize(uw);
  system.initial_state(levels[0].data());
  mark(static_cast<std::size_t>(store.find(levels[0].data())), 0);
  auto expander = system.make_expander();
  CollectSuccessors succ(w);
  auto expand = [&](const std::uint64_t* state, std::uint32_t level) {
    succ.clear();
    if (reduction) {
      expander->expand_reduced(state, succ, ~PropertyMask{0}, Visited(store, level_of, level));
    } else {
      expander->expand(state, succ);
    }
  };
  for (std::uint32_t k = 0; k < max_depth; ++k) {
    std::vector<std::uint64_t> next;
    const auto& level = levels[k];
    for (std::size_t i = 0; i < level.size(); i += uw) {
      expand(&level[i], k);
      for (std::size_t j = 0; j < succ.states.size(); j += uw) {
        const std::int64_t slot = store.find(&succ.states[j]);
        if (slot < 0) throw std::logic_error("counterexample replay met a state the search never stored");
        if (is_seen(static_cast<std::size_t>(slot))) continue;
        mark(static_cast<std::size_t>(slot), k + 1);
        next.insert(next.end(), &succ.states[j], &succ.states[j] + uw);
      }
    }
    levels.push_back(std::move(next));
  }

  std::vector<Counterexample> out;
  for (const ViolationSite& site : sites) {
    Counterexample cx;
    std::vector<std::uint64_t> current = site.state;
    std::vector<std::vector<std::uint64_t>> rev_states{current};
    std::vector<std::uint64_t> rev_labels;
    for (std::uint32_t k = site.depth; k > 0; --k) {
      bool found = false;
      const auto& level = levels[k - 1];
      for (std::size_t i = 0; i < level.size() && !found; i += uw) {
        expand(&level[i], k - 1);
        for (std::size_t j = 0; j < succ.labels.size(); ++j) {
          if (std::equal(current.begin(), current.end(), succ.states.begin() + static_cast<std::ptrdiff_t>(j * uw))) {
            rev_labels.push_back(succ.labels[j]);
            current.assign(level.begin() + static_cast<std::ptrdiff_t>(i), level.begin() + static_cast<std::ptrdiff_t>(i + uw));
            rev_states.push_back(current);
            found = true;
            break;
          }
        }
      }
      if (!found) throw std::logic_error("counterexample replay found no predecessor");
    }
    cx.states.assign(rev_states.rbegin(), rev_states.rend());
    cx.labels.assign(rev_labels.rbegin(), rev_labels.rend());
    if (site.step_label) {
      cx.labels.push_back(*site.step_label);
      cx.states.push_back(site.step_successor);
      cx.ends_with_violating_step = true;
    }
    out.push_back(std::move(cx));
  }
  return out;
}

}  // namespace

std::vector<Counterexample> rebuild_counterexamples(const TransitionSystem& system, const StateStore& store,
                                                    const std::vector<ViolationSite>& sites, bool reduction) {
  std::uint32_t max_depth = 0;
  for (const auto& s : sites) max_depth = std::max(max_depth, s.depth);
  // Levels 0..max_depth, and one value beyond them for "unseen".
  if (max_depth < std::numeric_limits<std::uint8_t>::max()) return replay<std::uint8_t>(system, store, sites, reduction, max_depth);
  if (max_depth < std::numeric_limits<std::uint16_t>::max()) return replay<std::uint16_t>(system, store, sites, reduction, max_depth);
  return replay<std::uint32_t>(system, store, sites, reduction, max_depth);
}

}  // namespace morphcheck::checker::detail
