// Seeds for the Z3 engine (symbolic_seeds.hpp). A candidate fact or lemma
// false in a seed is not invariant, so Houdini and the strengthening need
// not ask Z3 to find that out; on the organisms most candidates go this
// way, and Z3's queries are left with the few that may be inductive. This
// is a speed-up only: whatever survives the seeds is still checked
// inductive by Z3 for every K, and a partial exploration only leaves more
// candidates for Z3 to drop.
//
// Each K gets an equal share of the budget. A K whose whole state space
// fits in its share is explored completely. One that does not is explored
// twice: breadth first until the share is spent (every short run), then as
// a beam, a breadth-first search that keeps at most a fixed number of
// states per level, so that its states reach the end of the assembly.
// Without the beam, organism 2 at K = 2 (9.5 million states, depth 110)
// gave seeds only from the first few dozen levels, and the strengthening
// spent most of its queries dropping lemmas that deep states break.
//
// Seeds are also kept within the memory limit: the Z3 queries that follow
// need what the seeds leave. The exploration takes at most half of what the
// limit leaves when it starts, and every allocation it makes that can be
// large (a visited-set growth, the next level, the seed table and its final
// sort, a beam's thinning) is first checked against the process's resident
// memory; when one does not fit, the exploration ends with the seeds so
// far. Checked after the fact, the seeds' growths (50 to 100 MiB on organism
// 2) took the Z3 engine to 112-183% of --max-memory (issue 27, item 5).
//
// How many seeds are enough was measured on organism 2 (hardened, multiple
// entries; docs/performance.md): with 500,000 expanded states the
// strengthening of beacon-discipline and no-deadlock spent its time
// dropping lemmas that unexplored states break and proved neither; with
// 3,000,000 (3.7 million distinct seeds) it kept 517 of the 518 lemmas it
// tried and proved both.

#include "symbolic_seeds.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "memory_budget.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/state_store.hpp"
#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::checker {

SeedStates::SeedStates(int sites, int counters, int robots)
    : width_(static_cast<std::size_t>(sites + robots)), sites_(sites), counters_(counters) {}

void SeedStates::get(std::size_t i, SymbolicState& out) const {
  const std::uint16_t* row = rows_.data() + i * width_;
  out.site.assign(row, row + sites_);
  out.count.assign(static_cast<std::size_t>(counters_), 0);
  for (std::size_t j = static_cast<std::size_t>(sites_); j < width_; ++j) {
    if (row[j] != 0) ++out.count[row[j] - 1u];
  }
}

void SeedStates::add(const model::Decoded& d, int free_slots) {
  const std::size_t robots = width_ - static_cast<std::size_t>(sites_);
  if (static_cast<std::size_t>(free_slots) > robots) throw std::logic_error("a seed wider than its table");
  for (int s = 0; s < sites_; ++s) rows_.push_back(d.site_code[static_cast<std::size_t>(s)]);
  // Decoded keeps the codes sorted, so equal multisets give equal rows.
  for (std::size_t r = 0; r < robots; ++r) {
    rows_.push_back(r < static_cast<std::size_t>(free_slots) ? d.free_code[r] : std::uint16_t{0});
  }
}

std::size_t SeedStates::bytes_to_add_and_finish() const {
  const std::size_t growth = detail::growth_bytes(rows_, width_);
  if (growth == 0) return 0;  // checked at the last growth, for this capacity
  // finish() at the new capacity: the sort order (a row index per row) and the copy.
  const std::size_t capacity = growth / sizeof(std::uint16_t);
  return growth + capacity / std::max<std::size_t>(width_, 1) * sizeof(std::uint32_t) + capacity * sizeof(std::uint16_t);
}

void SeedStates::finish() {
  const std::size_t n = size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto row = [&](std::uint32_t i) { return rows_.data() + static_cast<std::size_t>(i) * width_; };
  auto less = [&](std::uint32_t a, std::uint32_t b) { return std::lexicographical_compare(row(a), row(a) + width_, row(b), row(b) + width_); };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint16_t> distinct;
  distinct.reserve(rows_.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && std::equal(row(order[k]), row(order[k]) + width_, row(order[k - 1]))) continue;
    distinct.insert(distinct.end(), row(order[k]), row(order[k]) + width_);
  }
  distinct.shrink_to_fit();
  rows_ = std::move(distinct);
}

namespace {

/// The seeds' share of the memory limit: half of what it leaves when they
/// start (0: no limit).
class SeedMemory {
 public:
  explicit SeedMemory(std::size_t limit) {
    const std::size_t now = detail::resident_bytes();
    if (limit != 0) cap_ = now + (limit > now ? (limit - now) / 2 : 0);
  }
  /// Whether `bytes` more fit the share; once one does not, none does.
  bool room(std::size_t bytes) {
    if (cap_ == 0 || bytes == 0) return !spent_;
    if (!spent_ && detail::resident_bytes() + bytes > cap_) spent_ = true;
    return !spent_;
  }
  bool spent() const { return spent_; }

 private:
  std::size_t cap_ = 0;
  bool spent_ = false;
};

struct Collect final : SuccessorVisitor {
  int words;
  std::vector<std::uint64_t>& out;
  Collect(int w, std::vector<std::uint64_t>& o) : words(w), out(o) {}
  void operator()(const std::uint64_t* s, std::uint64_t, PropertyMask) override { out.insert(out.end(), s, s + words); }
};

/// Keeps the `width` states of smallest hash: a choice that depends on the
/// states only, so the seeds are the same on every run. False, and the
/// level kept whole, when the memory it takes does not fit.
bool thin(std::vector<std::uint64_t>& level, int words, std::size_t width, SeedMemory& memory) {
  const auto w = static_cast<std::size_t>(words);
  const std::size_t n = level.size() / w;
  if (n <= width) return true;
  if (!memory.room(n * sizeof(std::pair<std::uint64_t, std::size_t>) + width * w * sizeof(std::uint64_t))) return false;
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i) order.emplace_back(StateStore::hash(&level[i * w], words), i);
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width), order.end());
  order.resize(width);
  std::sort(order.begin(), order.end());
  std::vector<std::uint64_t> kept;
  kept.reserve(width * w);
  for (const auto& [h, i] : order) kept.insert(kept.end(), &level[i * w], &level[i * w] + w);
  level = std::move(kept);
  return true;
}

/// Breadth first from the initial state, expanding at most `budget` states;
/// with `width` > 0 each level is thinned to that many. Returns whether the
/// whole state space was expanded, or the stop was set or the memory spent
/// (no retry then).
bool explore(const model::AbstractModel& mk, const ProtocolSystem& sys, std::size_t budget, std::size_t width,
             SeedStates& into, const std::atomic<bool>* stop, SeedMemory& memory) {
  const int words = sys.words();
  const auto w = static_cast<std::size_t>(words);
  auto ex = sys.make_expander();
  StateStore seen(words, StoreKind::automatic, word_bits_of(sys));
  // False: the memory is spent, and the state was not inserted.
  auto insert = [&](const std::uint64_t* s, bool& fresh) {
    const std::uint64_t h = seen.key_hash(s);
    const int shard = StateStore::shard_of(h);
    if (!memory.room(seen.growth_bytes(shard))) return false;
    fresh = seen.insert(shard, h, s);
    return true;
  };
  std::vector<std::uint64_t> level(w), next, successors;
  sys.initial_state(level.data());
  bool fresh = false;
  if (!insert(level.data(), fresh)) return true;
  model::Decoded d;
  while (!level.empty()) {
    next.clear();
    for (std::size_t i = 0; i < level.size(); i += w) {
      if (budget == 0) return false;
      // Checked every 4096 states: a load per state would cost nothing
      // either, but the stop need not be quicker than that.
      if ((budget & 4095) == 0 && stop != nullptr && stop->load(std::memory_order_relaxed)) return true;
      --budget;
      if (!memory.room(into.bytes_to_add_and_finish())) return true;
      mk.decode(&level[i], d);
      into.add(d, mk.free_slots());
      successors.clear();
      Collect c(words, successors);
      ex->expand(&level[i], c);
      if (!memory.room(detail::growth_bytes(next, successors.size()))) return true;
      for (std::size_t j = 0; j < successors.size(); j += w) {
        if (!insert(&successors[j], fresh)) return true;
        if (fresh) next.insert(next.end(), &successors[j], &successors[j] + w);
      }
    }
    if (width > 0 && !thin(next, words, width, memory)) return true;
    level.swap(next);
  }
  return true;
}

}  // namespace

SeedStates explicit_seeds(const model::AbstractModel& m, int max_k, std::size_t max_states, const std::atomic<bool>* stop,
                          std::size_t max_memory_bytes) {
  if (max_k <= 0) return {};
  // At most max_k robots, and one more where robots die (a newcomer joins
  // before the dead one's slot is freed).
  SeedStates out(static_cast<int>(m.sites().size()), m.free_codes() - 1, max_k + 1);
  const std::size_t share = max_states / static_cast<std::size_t>(max_k);
  // The beam's width: enough levels for the deepest assemblies the suite
  // knows (organism 2 at K = 2 ends at depth 110) within the share.
  const std::size_t width = std::max<std::size_t>(64, share / 256);
  SeedMemory memory(max_memory_bytes);
  for (int k = 1; k <= max_k && share > 0 && !(stop != nullptr && stop->load()) && !memory.spent(); ++k) {
    try {
      const model::AbstractModel mk(model::with_free_robots(m.instance(), k));  // exactly K: every state is a reachable one
      const ProtocolSystem sys(mk);
      if (!explore(mk, sys, share, 0, out, stop, memory)) explore(mk, sys, share, width, out, stop, memory);
    } catch (const std::exception&) {
      // An instance this K cannot build, or a run the explicit model cannot
      // represent (ModelLimitation): the states collected so far are still reachable.
    }
  }
  out.finish();
  return out;
}

}  // namespace morphcheck::checker
