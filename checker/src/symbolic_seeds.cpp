// Seeds for the Z3 engine's Houdini (symbolic_invariant.cpp): states the
// explicit model reaches at small K, as the symbolic encoding sees them.
// A candidate fact false in one of them is not invariant, so Houdini need
// not ask Z3 to find that out; on the organisms most candidates go this way,
// and Z3's queries are left with the few that may be inductive. This is a
// speed-up only: whatever survives the seeds is still checked inductive by
// Z3 for every K, and a partial exploration (the state budget) only leaves
// more candidates for Z3 to drop.

#include <set>
#include <unordered_set>

#include "morphcheck/checker/protocol_system.hpp"
#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

namespace {

struct WordsHash {
  std::size_t operator()(const std::vector<std::uint64_t>& v) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t w : v) h = (h ^ w) * 0xff51afd7ed558ccdull, h ^= h >> 32;
    return static_cast<std::size_t>(h);
  }
};

struct Collect final : SuccessorVisitor {
  int words;
  std::vector<std::vector<std::uint64_t>> out;
  explicit Collect(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t, PropertyMask) override { out.emplace_back(s, s + words); }
};

}  // namespace

std::vector<SymbolicState> explicit_seeds(const model::AbstractModel& m, int max_k, std::size_t max_states) {
  std::set<SymbolicState> distinct;
  std::size_t budget = max_states;
  for (int k = 1; k <= max_k && budget > 0; ++k) {
    model::Instance inst = m.instance();
    inst.free_robots = k;
    inst.free_cap = 0;  // exactly K robots: every state is a reachable one
    try {
      const model::AbstractModel mk(inst);
      const ProtocolSystem sys(mk);
      auto ex = sys.make_expander();
      std::unordered_set<std::vector<std::uint64_t>, WordsHash> seen;
      std::vector<std::vector<std::uint64_t>> level(1, std::vector<std::uint64_t>(static_cast<std::size_t>(sys.words())));
      sys.initial_state(level[0].data());
      seen.insert(level[0]);
      // Breadth first, so that a budget cut keeps every short run.
      while (!level.empty() && budget > 0) {
        std::vector<std::vector<std::uint64_t>> next;
        for (const auto& s : level) {
          if (budget == 0) break;
          --budget;
          distinct.insert(symbolic_state(mk, s.data()));
          Collect c(sys.words());
          ex->expand(s.data(), c);
          for (auto& t : c.out) {
            if (seen.insert(t).second) next.push_back(std::move(t));
          }
        }
        level = std::move(next);
      }
    } catch (const std::exception&) {
      // An instance this K cannot build, or a run the explicit model cannot
      // represent (ModelLimitation): the states collected so far are still reachable.
    }
  }
  return {distinct.begin(), distinct.end()};
}

}  // namespace morphcheck::checker
