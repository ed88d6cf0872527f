// An inductive invariant for the Z3 engine's all-K proofs (docs/checker.md,
// "The Z3 engine"), found with Houdini before Spacer runs. The candidates
// are simple facts about one site or one or two free-robot codes:
//   - site s never has site code k (the site codebook is shared by every
//     site, so many pairs never occur);
//   - no robot ever has free code c;
//   - at most one robot has free code c (c not Flocking);
//   - while a robot has code c, the site of c never has code k;
//   - no two robots at one site have codes c and d at once.
// Every candidate true in the initial state is kept, except those false in
// a state the explicit model reaches at small K (the seeds: such a fact is
// no invariant, and dropping it first spares Z3 the rounds that would find
// that out). A query asks for a step of one guarded command from a state
// satisfying the domain and every kept candidate to one breaking some; those
// broken are dropped, until no command has such a step. What is left is
// inductive: it holds in every reachable state, for every K (the relation
// does not depend on K). Houdini's answer is the largest inductive subset of
// the candidates, so the seeds change how fast it is found, not what it is.

#include <fmt/format.h>

#include <chrono>

#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

namespace {

z3::expr candidate_over(SymbolicEncoding& enc, const DomainInvariant::Fact& f, const Frame& fr) {
  const auto n = [&](int c) { return fr.count[static_cast<std::size_t>(c - 1)]; };
  switch (f.kind) {
    case DomainInvariant::Kind::SiteNot: return fr.site[static_cast<std::size_t>(f.a)] != f.b;
    case DomainInvariant::Kind::CodeUnused: return n(f.a) == 0;
    case DomainInvariant::Kind::AtMostOne: return n(f.a) <= 1;
    case DomainInvariant::Kind::CodeExcludesSite: return n(f.a) == 0 || fr.site[static_cast<std::size_t>(f.b)] != f.c;
    case DomainInvariant::Kind::CodesExclusive: return n(f.a) == 0 || n(f.b) == 0;
  }
  return enc.ctx().bool_val(true);
}

}  // namespace

bool DomainInvariant::Fact::holds(const SymbolicState& s) const {
  const auto n = [&](int code) { return s.count[static_cast<std::size_t>(code - 1)]; };
  switch (kind) {
    case Kind::SiteNot: return s.site[static_cast<std::size_t>(a)] != b;
    case Kind::CodeUnused: return n(a) == 0;
    case Kind::AtMostOne: return n(a) <= 1;
    case Kind::CodeExcludesSite: return n(a) == 0 || s.site[static_cast<std::size_t>(b)] != c;
    case Kind::CodesExclusive: return n(a) == 0 || n(b) == 0;
  }
  return true;
}

z3::expr DomainInvariant::over(SymbolicEncoding& enc, const Frame& f) const {
  z3::context& ctx = enc.ctx();
  if (!inductive) return ctx.bool_val(true);
  z3::expr_vector all(ctx);
  all.push_back(enc.rename(enc.domain(), enc.x(), f));
  for (const Fact& fact : facts) all.push_back(candidate_over(enc, fact, f));
  return z3::mk_and(all);
}

bool DomainInvariant::holds(const SymbolicState& s) const {
  if (!inductive) return true;
  for (std::size_t i = 0; i < s.site.size(); ++i) {
    if (s.site[i] < 0 || s.site[i] >= site_codes) return false;
  }
  for (int c : s.count) {
    if (c < 0) return false;
  }
  for (const Fact& f : facts) {
    if (!f.holds(s)) return false;
  }
  return true;
}

int DomainInvariant::count(Kind k) const {
  int n = 0;
  for (const Fact& f : facts) n += f.kind == k ? 1 : 0;
  return n;
}

bool DomainInvariant::code_unused(int c) const {
  for (const Fact& f : facts) {
    if (f.kind == Kind::CodeUnused && f.a == c) return true;
  }
  return false;
}

DomainInvariant find_domain_invariant(SymbolicEncoding& enc, double seconds, const SeedStates& seeds,
                                      const std::atomic<bool>* stop) {
  auto stopped = [&] { return stop != nullptr && stop->load(std::memory_order_relaxed); };
  z3::context& ctx = enc.ctx();
  const model::AbstractModel& m = enc.model();
  const Frame& x = enc.x();
  const Frame& y = enc.y();
  const int sites = static_cast<int>(x.site.size());
  const int codes = m.free_codes();  // codes 1 .. codes - 1
  const int flocking = m.flocking_code();
  DomainInvariant inv;
  inv.site_codes = m.site_codes();
  using Kind = DomainInvariant::Kind;
  // Candidates true in the initial state (every site code 0, every robot Flocking).
  std::vector<DomainInvariant::Fact> cands;
  for (int s = 0; s < sites; ++s) {
    for (int k = 1; k < m.site_codes(); ++k) cands.push_back({Kind::SiteNot, s, k, 0});
  }
  std::vector<std::vector<int>> at_site(static_cast<std::size_t>(sites));
  for (int c = 1; c < codes; ++c) {
    if (c == flocking) continue;
    cands.push_back({Kind::CodeUnused, c, 0, 0});
    cands.push_back({Kind::AtMostOne, c, 0, 0});
    const model::FreeRobot& f = m.free_robot(static_cast<std::uint16_t>(c));
    if (!model::has_site(f) || f.site >= sites) continue;
    at_site[f.site].push_back(c);
    for (int k = 1; k < m.site_codes(); ++k) cands.push_back({Kind::CodeExcludesSite, c, f.site, k});
  }
  for (const auto& group : at_site) {
    for (std::size_t i = 0; i < group.size(); ++i) {
      for (std::size_t j = i + 1; j < group.size(); ++j) cands.push_back({Kind::CodesExclusive, group[i], group[j], 0});
    }
  }

  // The seeds: a candidate false in a reachable state is no invariant.
  // Only the candidates still alive are checked on each seed (millions of
  // seeds, thousands of candidates, most dropped by the first few seeds).
  std::vector<bool> kept(cands.size(), true);
  inv.seeds = static_cast<int>(seeds.size());
  std::vector<std::size_t> alive(cands.size());
  for (std::size_t i = 0; i < alive.size(); ++i) alive[i] = i;
  std::size_t seen = 0;
  bool stopped_in_seeds = false;
  seeds.for_each([&](const SymbolicState& s) {
    // Millions of seeds: a stop is noticed every 4096 of them.
    if (stopped_in_seeds || ((++seen & 4095) == 0 && (stopped_in_seeds = stopped()))) return;
    std::erase_if(alive, [&](std::size_t i) {
      if (cands[i].holds(s)) return false;
      kept[i] = false;
      ++inv.seeded_out;
      return true;
    });
  });

  const auto start = std::chrono::steady_clock::now();
  z3::solver solver(ctx);
  solver.add(enc.domain());
  std::vector<z3::expr> lits, next;  // by candidate index; a seeded-out one is never asked about
  for (std::size_t i = 0; i < cands.size(); ++i) {
    lits.push_back(ctx.bool_const(fmt::format("keep{}", i).c_str()));
    if (!kept[i]) {
      next.push_back(ctx.bool_val(true));
      continue;
    }
    solver.add(z3::implies(lits.back(), candidate_over(enc, cands[i], x)));
    next.push_back(candidate_over(enc, cands[i], y));
  }
  // One literal per guarded command: a query is about one command's steps
  // (the relation is their disjunction), a conjunction Z3 decides quickly
  // where the whole disjunction over hundreds of commands did not.
  const std::vector<Rule>& rules = enc.rules();
  std::vector<z3::expr> command;
  for (std::size_t r = 0; r < rules.size(); ++r) {
    command.push_back(ctx.bool_const(fmt::format("command{}", r).c_str()));
    solver.add(z3::implies(command.back(), rules[r].guard && rules[r].effect));
  }
  const z3::expr next_in_domain = enc.rename(enc.domain(), x, y);
  auto give_up = [&] {  // nothing assumed; the report still says how far Houdini got
    DomainInvariant none;
    none.rounds = inv.rounds;
    none.queries = inv.queries;
    none.seeds = inv.seeds;
    none.seeded_out = inv.seeded_out;
    none.candidates = static_cast<int>(cands.size());
    return none;
  };
  if (stopped_in_seeds) return give_up();
  // "Some kept candidate breaks", renewed after every drop.
  z3::expr ask = ctx.bool_val(true);
  auto renew_ask = [&] {
    z3::expr_vector broken(ctx);
    broken.push_back(!next_in_domain);
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if (kept[i]) broken.push_back(!next[i]);
    }
    ask = ctx.bool_const(fmt::format("houdini_round{}", inv.rounds).c_str());
    solver.add(z3::implies(ask, z3::mk_or(broken)));
  };
  renew_ask();
  // Passes over the commands until none has a step leaving the kept
  // candidates: then no step does, i.e. they are inductive. A command
  // found clean stays clean until the next drop (clean_at: the round).
  std::vector<int> clean_at(rules.size(), -1);
  for (bool all_clean = false; !all_clean;) {
    all_clean = true;
    for (std::size_t r = 0; r < rules.size(); ++r) {
      while (clean_at[r] != inv.rounds) {
        all_clean = false;
        z3::expr_vector assumptions(ctx);
        for (std::size_t i = 0; i < cands.size(); ++i) {
          if (kept[i]) assumptions.push_back(lits[i]);
        }
        assumptions.push_back(command[r]);
        assumptions.push_back(ask);
        if (stopped()) return give_up();
        if (seconds > 0) {
          // One budget for every query.
          const double left = seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (left <= 0) return give_up();
          set_timeout(solver, left);
        }
        ++inv.queries;
        z3::check_result answer = z3::unknown;
        try {
          answer = solver.check(assumptions);
        } catch (const z3::exception&) {
        }
        if (answer == z3::unsat) {  // this command's steps keep every kept candidate
          clean_at[r] = inv.rounds;
          break;
        }
        if (answer == z3::unknown) return give_up();  // not known inductive: assume nothing
        const z3::model mdl = solver.get_model();
        int dropped = 0;
        for (std::size_t i = 0; i < cands.size(); ++i) {
          if (!kept[i] || mdl.eval(next[i], true).is_true()) continue;
          kept[i] = false;
          ++dropped;
        }
        if (dropped == 0) return give_up();  // the domain itself is left: assume nothing
        ++inv.rounds;
        renew_ask();
      }
    }
  }
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (kept[i]) inv.facts.push_back(cands[i]);
  }
  inv.candidates = static_cast<int>(cands.size());
  inv.inductive = true;
  return inv;
}

}  // namespace morphcheck::checker
