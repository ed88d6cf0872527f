// Seeds for the Z3 engine's Houdini (symbolic_invariant.cpp) and its
// strengthening (symbolic_strengthen.cpp): states the explicit model
// reaches at small K, as the symbolic encoding sees them. A candidate fact
// false in one of them is not invariant, so Houdini need not ask Z3 to find
// that out; on the organisms most candidates go this way, and Z3's queries
// are left with the few that may be inductive. This is a speed-up only:
// whatever survives the seeds is still checked inductive by Z3 for every K,
// and a partial exploration only leaves more candidates for Z3 to drop.
//
// Each K gets an equal share of the budget. A K whose whole state space
// fits in its share is explored completely. One that does not is explored
// twice: breadth first until the share is spent (every short run), then as
// a beam, a breadth-first search that keeps at most a fixed number of
// states per level, so that its states reach the end of the assembly.
// Without the beam, organism 2 at K = 2 (9.5 million states, depth 110)
// gave seeds only from the first few dozen levels, and the strengthening
// spent most of its queries dropping lemmas that deep states break.

#include <algorithm>
#include <set>
#include <unordered_set>

#include "morphcheck/checker/protocol_system.hpp"
#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

namespace {

using Words = std::vector<std::uint64_t>;

std::uint64_t words_hash(const Words& v) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::uint64_t w : v) h = (h ^ w) * 0xff51afd7ed558ccdull, h ^= h >> 32;
  return h;
}

struct WordsHash {
  std::size_t operator()(const Words& v) const { return static_cast<std::size_t>(words_hash(v)); }
};

struct Collect final : SuccessorVisitor {
  int words;
  std::vector<Words> out;
  explicit Collect(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t, PropertyMask) override { out.emplace_back(s, s + words); }
};

/// Keeps the `width` states of smallest hash: a choice that depends on the
/// states only, so the seeds are the same on every run.
void thin(std::vector<Words>& level, std::size_t width) {
  if (level.size() <= width) return;
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(level.size());
  for (std::size_t i = 0; i < level.size(); ++i) order.emplace_back(words_hash(level[i]), i);
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width), order.end());
  order.resize(width);
  std::sort(order.begin(), order.end());
  std::vector<Words> kept;
  kept.reserve(width);
  for (const auto& [h, i] : order) kept.push_back(std::move(level[i]));
  level = std::move(kept);
}

/// Breadth first from the initial state, expanding at most `budget` states;
/// with `width` > 0 each level is thinned to that many. Returns whether the
/// whole state space was expanded.
bool explore(const model::AbstractModel& mk, const ProtocolSystem& sys, std::size_t budget, std::size_t width,
             std::set<SymbolicState>& into) {
  auto ex = sys.make_expander();
  std::unordered_set<Words, WordsHash> seen;
  std::vector<Words> level(1, Words(static_cast<std::size_t>(sys.words())));
  sys.initial_state(level[0].data());
  seen.insert(level[0]);
  while (!level.empty()) {
    std::vector<Words> next;
    for (const Words& s : level) {
      if (budget == 0) return false;
      --budget;
      into.insert(symbolic_state(mk, s.data()));
      Collect c(sys.words());
      ex->expand(s.data(), c);
      for (Words& t : c.out) {
        if (seen.insert(t).second) next.push_back(std::move(t));
      }
    }
    if (width > 0) thin(next, width);
    level = std::move(next);
  }
  return true;
}

}  // namespace

std::vector<SymbolicState> explicit_seeds(const model::AbstractModel& m, int max_k, std::size_t max_states) {
  std::set<SymbolicState> distinct;
  if (max_k <= 0) return {};
  const std::size_t share = max_states / static_cast<std::size_t>(max_k);
  // The beam's width: enough levels for the deepest assemblies the suite
  // knows (organism 2 at K = 2 ends at depth 110) within the share.
  const std::size_t width = std::max<std::size_t>(64, share / 256);
  for (int k = 1; k <= max_k && share > 0; ++k) {
    model::Instance inst = m.instance();
    inst.free_robots = k;
    inst.free_cap = 0;  // exactly K robots: every state is a reachable one
    try {
      const model::AbstractModel mk(inst);
      const ProtocolSystem sys(mk);
      if (!explore(mk, sys, share, 0, distinct)) explore(mk, sys, share, width, distinct);
    } catch (const std::exception&) {
      // An instance this K cannot build, or a run the explicit model cannot
      // represent (ModelLimitation): the states collected so far are still reachable.
    }
  }
  return {distinct.begin(), distinct.end()};
}

}  // namespace morphcheck::checker
