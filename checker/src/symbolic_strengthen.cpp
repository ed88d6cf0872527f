// Strengthening for the Z3 engine's all-K proofs (docs/z3-engine.md, "How a
// property is decided", step 4, strengthening): a property
// P that the Houdini invariant neither excludes nor makes 1-inductive is
// tried here before Spacer. The method is Houdini again, with P kept:
//
//   - a query asks for a step of one guarded command from a state of the
//     invariant, of P and of every kept lemma, to a state that breaks P or
//     a kept lemma;
//   - a kept lemma the step breaks is dropped (as in Houdini);
//   - when the step breaks P, its first state (a counterexample to
//     induction) is blocked: new lemmas are made that are false in it, each
//     "not (A and B)" for two facts A, B of that state ("site s has code k",
//     "at least l robots have code c", or the negation of the latter), and
//     only those true in every state the explicit engine reaches at
//     K = 1..3 (the seeds) are added: a lemma false in a reachable state is
//     no invariant;
//   - when no new lemma can block it, the method gives up.
//
// When no command has such a step, P and the kept lemmas together are
// inductive relative to the invariant (which is inductive by itself); Z3
// then checks that the initial state satisfies them, for every K, and P
// holds in every reachable state, for every K. Nothing is assumed: the
// seeds only choose which lemmas are tried. Lemmas ever dropped are never
// tried again, so the method ends.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bitset>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>
#include <unordered_set>

#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

namespace {

using Atom = StrengthenLemma::Atom;

// Atom ids for the seed tables: site atoms first, then count atoms (c, l).
struct AtomIds {
  int sites = 0, site_codes = 0, codes = 0;  // codes: free codes 1 .. codes - 1
  int site_atom(int s, int v) const { return s * site_codes + v; }
  int count_atom(int c, int l) const { return sites * site_codes + (c - 1) * 2 + (l - 1); }
};

/// What the seeds say, per positive atom A: in how many seeds A holds, and
/// which values every other variable takes in them (a site's codes; a
/// counter's class 0, 1, or 2 for "two or more"). Counters are 0 in most
/// seeds, so per (A, counter) only the seeds where it is positive are
/// counted; class 0 occurs with A when fewer than all of A's seeds have it.
/// Which atoms occur together, and which counts A implies, follow from that.
struct SeedTables {
  AtomIds ids;
  std::vector<std::uint32_t> atom_seeds;      // [atom]
  std::vector<std::bitset<256>> site_values;  // [atom * sites + site]
  std::vector<std::uint32_t> nonzero;         // [atom * counters + c - 1]
  std::vector<std::uint8_t> count_classes;    // [atom * counters + c - 1]: bits for classes 1 and 2

  SeedTables(const AtomIds& i, const SeedStates& seeds) : ids(i) {
    const std::size_t na = static_cast<std::size_t>(ids.sites * ids.site_codes + (ids.codes - 1) * 2);
    atom_seeds.assign(na, 0);
    site_values.assign(na * static_cast<std::size_t>(ids.sites), {});
    nonzero.assign(na * counters(), 0);
    count_classes.assign(na * counters(), 0);
    std::vector<int> pos, present;
    seeds.for_each([&](const SymbolicState& s) {
      pos.clear();
      present.clear();
      for (int a = 0; a < ids.sites; ++a) pos.push_back(ids.site_atom(a, s.site[static_cast<std::size_t>(a)]));
      for (int c = 1; c < ids.codes; ++c) {
        const int n = s.count[static_cast<std::size_t>(c - 1)];
        if (n >= 1) pos.push_back(ids.count_atom(c, 1)), present.push_back(c);
        if (n >= 2) pos.push_back(ids.count_atom(c, 2));
      }
      for (int a : pos) {
        const std::size_t at = static_cast<std::size_t>(a);
        ++atom_seeds[at];
        for (int v = 0; v < ids.sites; ++v) site_values[site_slot(at, v)].set(static_cast<std::size_t>(s.site[static_cast<std::size_t>(v)]));
        for (int c : present) {
          ++nonzero[count_slot(at, c)];
          count_classes[count_slot(at, c)] |= static_cast<std::uint8_t>(s.count[static_cast<std::size_t>(c - 1)] >= 2 ? 2 : 1);
        }
      }
    });
  }

  bool seen(int atom) const { return atom_seeds[static_cast<std::size_t>(atom)] != 0; }
  /// Some seed has both atoms.
  bool ever_together(int a, int b) const {
    const std::size_t at = static_cast<std::size_t>(a);
    const int base = ids.sites * ids.site_codes;
    if (b < base) return site_values[site_slot(at, b / ids.site_codes)].test(static_cast<std::size_t>(b % ids.site_codes));
    const int c = (b - base) / 2 + 1, l = (b - base) % 2 + 1;
    return l == 1 ? nonzero[count_slot(at, c)] != 0 : (count_classes[count_slot(at, c)] & 2u) != 0;
  }
  /// Every seed with atom a has count atom `count_atom` (a seen).
  bool implies(int a, int count_atom) const {
    const std::size_t at = static_cast<std::size_t>(a);
    const int r = count_atom - ids.sites * ids.site_codes;
    const int c = r / 2 + 1, l = r % 2 + 1;
    const bool always_positive = seen(a) && nonzero[count_slot(at, c)] == atom_seeds[at];
    return l == 1 ? always_positive : always_positive && !(count_classes[count_slot(at, c)] & 1u);
  }
  /// The values variable `var` (as in blocking_lemmas) takes in the seeds
  /// where atom `a` holds.
  std::vector<int> values_with(int a, int var) const {
    std::vector<int> out;
    const std::size_t at = static_cast<std::size_t>(a);
    if (var < ids.sites) {
      const auto& bits = site_values[site_slot(at, var)];
      for (int v = 0; v < ids.site_codes; ++v) {
        if (bits.test(static_cast<std::size_t>(v))) out.push_back(v);
      }
      return out;
    }
    const std::size_t j = count_slot(at, var - ids.sites + 1);
    if (nonzero[j] < atom_seeds[at]) out.push_back(0);
    if (count_classes[j] & 1u) out.push_back(1);
    if (count_classes[j] & 2u) out.push_back(2);
    return out;
  }

 private:
  std::size_t counters() const { return static_cast<std::size_t>(ids.codes - 1); }
  std::size_t site_slot(std::size_t atom, int site) const {
    return atom * static_cast<std::size_t>(ids.sites) + static_cast<std::size_t>(site);
  }
  std::size_t count_slot(std::size_t atom, int code) const { return atom * counters() + static_cast<std::size_t>(code - 1); }
};

z3::expr atom_over(const Atom& a, const Frame& f) {
  const z3::expr e = a.site ? f.site[static_cast<std::size_t>(a.var)] == a.value
                            : f.count[static_cast<std::size_t>(a.var - 1)] >= a.value;
  return a.negated ? !e : e;
}

bool atom_holds(const Atom& a, const SymbolicState& s) {
  const bool e = a.site ? s.site[static_cast<std::size_t>(a.var)] == a.value : s.count[static_cast<std::size_t>(a.var - 1)] >= a.value;
  return a.negated ? !e : e;
}

std::string atom_text(const Atom& a) {
  if (a.site) return fmt::format("site{} {} {}", a.var, a.negated ? "!=" : "==", a.value);
  return fmt::format("n{} {} {}", a.var, a.negated ? "<" : ">=", a.value);
}

/// Lemmas false in s, true in every seed (when there are seeds).
std::vector<StrengthenLemma> blocking_lemmas(const SymbolicState& s, const SeedTables& t, bool have_seeds,
                                             const std::vector<bool>* relevant) {
  const AtomIds& ids = t.ids;
  // Only atoms over relevant variables (null: every variable): site s is
  // variable s, the counter of code c variable sites + c - 1.
  auto skip = [&](bool site, int var) {
    return relevant && !(*relevant)[static_cast<std::size_t>(site ? var : ids.sites + var - 1)];
  };
  std::vector<StrengthenLemma> out;
  struct Pos {
    Atom atom;
    int id;
  };
  std::vector<Pos> pos;  // positive atoms true in s
  std::vector<std::pair<Atom, int>> absent;  // count atoms false in s (their negation is true in s)
  for (int a = 0; a < ids.sites; ++a) {
    if (skip(true, a)) continue;
    const int v = s.site[static_cast<std::size_t>(a)];
    pos.push_back({Atom{true, a, v, false}, ids.site_atom(a, v)});
  }
  for (int c = 1; c < ids.codes; ++c) {
    if (skip(false, c)) continue;
    const int n = s.count[static_cast<std::size_t>(c - 1)];
    for (int l = 1; l <= 2; ++l) {
      if (n >= l) {
        pos.push_back({Atom{false, c, l, false}, ids.count_atom(c, l)});
      } else {
        absent.emplace_back(Atom{false, c, l, false}, ids.count_atom(c, l));
      }
    }
  }
  // not A: no seed has A (Houdini's unit facts, now relative to P).
  for (const Pos& p : pos) {
    if (have_seeds && !t.seen(p.id)) out.push_back({p.atom, p.atom, {}});
  }
  // not (A and B), A and B positive: they never occur together in a seed.
  for (std::size_t x = 0; x < pos.size(); ++x) {
    for (std::size_t y = x + 1; y < pos.size(); ++y) {
      if (have_seeds && (!t.seen(pos[x].id) || !t.seen(pos[y].id))) continue;  // a unit fact's business (Houdini's)
      if (have_seeds && t.ever_together(pos[x].id, pos[y].id)) continue;
      out.push_back({pos[x].atom, pos[y].atom, {}});
    }
  }
  // not (A and n(c) < l), i.e. A implies n(c) >= l: every seed with A has it.
  if (have_seeds) {
    for (const Pos& p : pos) {
      if (!t.seen(p.id)) continue;
      for (const auto& [atom, id] : absent) {
        if (!t.implies(p.id, id)) continue;
        Atom neg = atom;
        neg.negated = true;
        out.push_back({p.atom, neg, {}});
      }
    }
  }
  return out;
}

/// Lemmas "A implies v in V", false in s, for A a fact of s and v another
/// variable, V the values v takes in the seeds where A holds: one such lemma
/// excludes every state like s whatever v's value outside V, where "not (A
/// and B)" excludes one value of v (organism 2's counterexamples to
/// induction came in families that differ only there). Only with seeds.
std::vector<StrengthenLemma> implication_lemmas(const SymbolicState& s, const SeedTables& t, const std::vector<bool>* relevant) {
  const AtomIds& ids = t.ids;
  const int nvars = ids.sites + ids.codes - 1;
  auto wanted = [&](int v) { return !relevant || (*relevant)[static_cast<std::size_t>(v)]; };
  auto value_of = [&](int v) {
    if (v < ids.sites) return s.site[static_cast<std::size_t>(v)];
    return std::min(s.count[static_cast<std::size_t>(v - ids.sites)], 2);
  };
  std::vector<std::pair<Atom, int>> facts;  // positive atoms of s, with their ids and variables
  std::vector<int> fact_var;
  for (int v = 0; v < nvars; ++v) {
    if (!wanted(v)) continue;
    if (v < ids.sites) {
      const int code = s.site[static_cast<std::size_t>(v)];
      facts.emplace_back(Atom{true, v, code, false}, ids.site_atom(v, code));
      fact_var.push_back(v);
    } else {
      const int c = v - ids.sites + 1;
      for (int l = 1; l <= std::min(s.count[static_cast<std::size_t>(c - 1)], 2); ++l) {
        facts.emplace_back(Atom{false, c, l, false}, ids.count_atom(c, l));
        fact_var.push_back(v);
      }
    }
  }
  std::vector<StrengthenLemma> out;
  for (std::size_t f = 0; f < facts.size(); ++f) {
    const auto& [atom, id] = facts[f];
    if (!t.seen(id)) continue;  // "not A" is a unit lemma (blocking_lemmas)
    for (int v = 0; v < nvars; ++v) {
      if (v == fact_var[f] || !wanted(v)) continue;
      std::vector<int> allowed = t.values_with(id, v);
      if (allowed.empty() || std::binary_search(allowed.begin(), allowed.end(), value_of(v))) continue;
      StrengthenLemma l{atom, Atom{v < ids.sites, v < ids.sites ? v : v - ids.sites + 1, 0, false}, std::move(allowed)};
      out.push_back(std::move(l));
    }
  }
  return out;
}

/// The state variables (by index, as in blocking_lemmas) e mentions.
std::vector<bool> vars_of(const z3::expr& e, const std::unordered_map<unsigned, std::size_t>& index, std::size_t size) {
  std::vector<bool> out(size, false);
  std::unordered_set<unsigned> seen;
  std::vector<z3::expr> todo{e};
  while (!todo.empty()) {
    const z3::expr t = todo.back();
    todo.pop_back();
    if (!seen.insert(t.id()).second) continue;
    if (t.is_app()) {
      if (t.num_args() == 0) {
        const auto it = index.find(t.id());
        if (it != index.end()) out[it->second] = true;
      }
      for (unsigned i = 0; i < t.num_args(); ++i) todo.push_back(t.arg(i));
    }
  }
  return out;
}

void mark(std::vector<bool>& into, const std::vector<bool>& from) {
  for (std::size_t i = 0; i < into.size(); ++i) into[i] = into[i] || from[i];
}

}  // namespace

bool StrengthenLemma::holds(const SymbolicState& s) const {
  if (allowed.empty()) return !(atom_holds(a, s) && atom_holds(b, s));
  const int v = b.site ? s.site[static_cast<std::size_t>(b.var)] : std::min(s.count[static_cast<std::size_t>(b.var - 1)], 2);
  return !atom_holds(a, s) || std::binary_search(allowed.begin(), allowed.end(), v);
}
z3::expr StrengthenLemma::over(const Frame& f) const {
  if (allowed.empty()) return !(atom_over(a, f) && atom_over(b, f));
  z3::context& ctx = f.k.ctx();
  z3::expr_vector in(ctx);
  for (int v : allowed) {
    if (b.site) {
      in.push_back(f.site[static_cast<std::size_t>(b.var)] == v);
    } else {
      const z3::expr& n = f.count[static_cast<std::size_t>(b.var - 1)];
      in.push_back(v == 2 ? n >= 2 : n == v);
    }
  }
  return !atom_over(a, f) || z3::mk_or(in);
}
std::string StrengthenLemma::text() const {
  if (!allowed.empty()) return fmt::format("{} implies {}{} in {{{}}}", atom_text(a), b.site ? "site" : "n", b.var, fmt::join(allowed, ","));
  return fmt::format("not ({} and {})", atom_text(a), atom_text(b));
}
std::string StrengthenLemma::key() const {
  if (!allowed.empty()) return text();
  std::string x = atom_text(a), y = atom_text(b);
  if (y < x) std::swap(x, y);
  return x + "|" + y;
}

Strengthening strengthen(SymbolicEncoding& enc, const DomainInvariant& dom, const std::vector<z3::expr>& proved, properties::PropertyId p,
                         const z3::expr& bad, const z3::expr& bad_step, const SeedStates& seeds, double seconds) {
  z3::context& ctx = enc.ctx();
  const Frame& x = enc.x();
  const Frame& y = enc.y();
  const model::AbstractModel& m = enc.model();
  AtomIds ids{static_cast<int>(x.site.size()), m.site_codes(), m.free_codes()};
  const SeedTables tables(ids, seeds);
  Strengthening out;
  const bool debug = std::getenv("MORPHCHECK_STRENGTHEN_DEBUG") != nullptr;
  const auto start = std::chrono::steady_clock::now();
  auto left = [&] { return seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  z3::solver solver(ctx);
  solver.add(dom.over(enc, x));
  for (const z3::expr& e : proved) solver.add(e);
  solver.add(!bad);  // P, kept: assumed in the first state of every step asked about
  const z3::expr bad_next = enc.rename(bad, x, y) || bad_step;
  const std::vector<Rule>& rules = enc.rules();
  std::vector<z3::expr> command;
  for (std::size_t r = 0; r < rules.size(); ++r) {
    command.push_back(ctx.bool_const(fmt::format("strengthen{}_command{}", static_cast<int>(p), r).c_str()));
    solver.add(z3::implies(command.back(), rules[r].guard && rules[r].effect));
  }
  // Relevance: the variables a rule's guard, the property and each lemma mention.
  const std::size_t nvars = x.site.size() + x.count.size();
  std::unordered_map<unsigned, std::size_t> var_index;
  for (std::size_t i = 0; i < x.site.size(); ++i) var_index.emplace(x.site[i].id(), i);
  for (std::size_t i = 0; i < x.count.size(); ++i) var_index.emplace(x.count[i].id(), x.site.size() + i);
  // The property's disjuncts (a beacon on at one site, a robot in one
  // cell, ...), each with the variables it mentions: a counterexample to
  // induction is blocked by lemmas over the variables of the disjuncts its
  // step makes true, not of all of them (on organism 2, a lemma over every
  // site the property mentions named the code of some unrelated site, and
  // each value of that site needed a lemma of its own).
  struct Part {
    z3::expr next;
    std::vector<bool> vars;
  };
  std::vector<Part> bad_parts;
  {
    std::vector<z3::expr> parts;
    if (bad.is_app() && bad.decl().decl_kind() == Z3_OP_OR) {
      for (unsigned i = 0; i < bad.num_args(); ++i) parts.push_back(bad.arg(i));
    } else {
      parts.push_back(bad);
    }
    for (const z3::expr& e : parts) bad_parts.push_back({enc.rename(e, x, y), vars_of(e, var_index, nvars)});
    bad_parts.push_back({bad_step, vars_of(bad_step, var_index, nvars)});
  }
  std::vector<std::vector<bool>> guard_vars(enc.rules().size());
  std::vector<std::vector<bool>> lemma_vars;
  std::vector<z3::expr> lemmas;  // over X: every lemma ever tried, by index
  std::vector<bool> kept;
  std::vector<int> blocks;  // per lemma: how many of its breaks were blocked
  constexpr int kBlocks = 4;
  std::vector<z3::expr> lits, next;
  std::unordered_set<std::string> tried;
  auto add_formula = [&](const z3::expr& over_x) {
    lemmas.push_back(over_x);
    kept.push_back(true);
    blocks.push_back(0);
    lemma_vars.push_back(vars_of(over_x, var_index, nvars));
    lits.push_back(ctx.bool_const(fmt::format("lemma{}_{}", static_cast<int>(p), lemmas.size()).c_str()));
    solver.add(z3::implies(lits.back(), over_x));
    next.push_back(enc.rename(over_x, x, y));
    ++out.lemmas_tried;
  };
  auto add_lemma = [&](const StrengthenLemma& l) {
    if (tried.insert(l.key()).second) add_formula(l.over(x));
  };
  // The free robots' total, which no two-fact lemma can state: K until the
  // target is complete (a newcomer joins whenever a robot docks), so never
  // 0 before then. Tried like any lemma (Houdini drops them if they fail).
  {
    z3::expr_vector all(ctx);
    for (const z3::expr& n : x.count) all.push_back(n);
    const z3::expr total = all.empty() ? ctx.int_val(0) : z3::sum(all);
    add_formula(enc.finished() || total >= 1);
    add_formula(enc.finished() || total == x.k);
    add_formula(total <= x.k);
  }
  z3::expr ask = ctx.bool_val(true);
  int epoch = 0;
  auto renew_ask = [&] {
    z3::expr_vector broken(ctx);
    broken.push_back(bad_next);
    for (std::size_t i = 0; i < lemmas.size(); ++i) {
      if (kept[i]) broken.push_back(!next[i]);
    }
    ask = ctx.bool_const(fmt::format("strengthen{}_round{}", static_cast<int>(p), epoch).c_str());
    solver.add(z3::implies(ask, z3::mk_or(broken)));
  };
  renew_ask();
  std::vector<int> clean_at(rules.size(), -1);
  for (bool all_clean = false; !all_clean;) {
    all_clean = true;
    for (std::size_t r = 0; r < rules.size(); ++r) {
      while (clean_at[r] != epoch) {
        all_clean = false;
        if (seconds > 0) {
          if (left() <= 0) return out;  // the time limit: not proved
          set_timeout(solver, left());
        }
        z3::expr_vector assumptions(ctx);
        for (std::size_t i = 0; i < lemmas.size(); ++i) {
          if (kept[i]) assumptions.push_back(lits[i]);
        }
        assumptions.push_back(command[r]);
        assumptions.push_back(ask);
        ++out.queries;
        z3::check_result answer = z3::unknown;
        try {
          answer = solver.check(assumptions);
        } catch (const z3::exception&) {
        }
        if (answer == z3::unsat) {
          clean_at[r] = epoch;
          break;
        }
        if (answer == z3::unknown) return out;
        const z3::model mdl = solver.get_model();
        // The step's first state is blocked when new lemmas can exclude it
        // (then the step says nothing against P or the kept lemmas); if
        // none can, a kept lemma it breaks is dropped (Houdini), and if it
        // breaks P, P is not proved this way.
        // A lemma whose breaks were blocked kBlocks times already is
        // dropped at the next: its breaking states differ in what does not
        // matter, and blocking each of them only adds lemmas that do not
        // help (found on organism 2).
        const bool p_broken = mdl.eval(bad_next, true).is_true();
        const SymbolicState s = enc.read(mdl, x);
        const std::size_t before = lemmas.size();
        std::vector<std::size_t> broken;
        bool spent = false;
        for (std::size_t i = 0; i < before; ++i) {
          if (kept[i] && !mdl.eval(next[i], true).is_true()) {
            broken.push_back(i);
            spent = spent || blocks[i] >= kBlocks;
          }
        }
        if (p_broken || !spent) {
          // First lemmas over the variables that matter here: those the
          // command's guard reads and those of what it breaks.
          if (guard_vars[r].empty()) guard_vars[r] = vars_of(rules[r].guard, var_index, nvars);
          std::vector<bool> relevant = guard_vars[r];
          if (p_broken) {
            for (const Part& part : bad_parts) {
              if (mdl.eval(part.next, true).is_true()) mark(relevant, part.vars);
            }
          }
          for (std::size_t i : broken) mark(relevant, lemma_vars[i]);
          // The strongest new lemmas first: implications over the relevant
          // variables, then pairs over them; for a counterexample to
          // induction, the same over every variable if those are spent.
          const bool have = !seeds.empty();
          auto block = [&](const std::vector<bool>* over) {
            if (have) {
              for (const StrengthenLemma& l : implication_lemmas(s, tables, over)) add_lemma(l);
            }
            if (lemmas.size() == before) {
              for (const StrengthenLemma& l : blocking_lemmas(s, tables, have, over)) add_lemma(l);
            }
          };
          block(&relevant);
          if (p_broken && lemmas.size() == before) block(nullptr);
        }
        const bool blocked = lemmas.size() > before;
        if (blocked) {
          for (std::size_t i : broken) ++blocks[i];
        }
        if (p_broken) ++out.ctis;
        if (debug) {
          std::string text;
          for (std::size_t i = 0; i < s.site.size(); ++i) text += fmt::format(" site{}={}", i, s.site[i]);
          for (std::size_t i = 0; i < s.count.size(); ++i) {
            if (s.count[i]) text += fmt::format(" n{}={}", i + 1, s.count[i]);
          }
          const SymbolicState t = enc.read(mdl, y);
          std::string after;
          for (std::size_t i = 0; i < t.site.size(); ++i) {
            if (t.site[i] != s.site[i]) after += fmt::format(" site{}={}", i, t.site[i]);
          }
          for (std::size_t i = 0; i < t.count.size(); ++i) {
            if (t.count[i] != s.count[i]) after += fmt::format(" n{}={}", i + 1, t.count[i]);
          }
          std::fprintf(stderr, "%s (command %zu):%s ->%s; %zu new lemmas\n", p_broken ? "cti" : "lemma break", r, text.c_str(),
                       after.c_str(), lemmas.size() - before);
        }
        if (!blocked) {
          if (p_broken) return out;  // nothing new blocks it: not proved
          for (std::size_t i : broken) {
            kept[i] = false;
            ++out.lemmas_dropped;
          }
        }
        ++epoch;
        renew_ask();
      }
    }
  }
  // Inductive together; the initial state must satisfy them for every K.
  z3::solver init(ctx);
  set_timeout(init, std::max(1.0, seconds > 0 ? left() : 0));
  init.add(enc.initial());
  z3::expr_vector all(ctx);
  all.push_back(!bad);
  for (std::size_t i = 0; i < lemmas.size(); ++i) {
    if (kept[i]) all.push_back(lemmas[i]);
  }
  init.add(!z3::mk_and(all));
  try {
    if (init.check() != z3::unsat) return out;
  } catch (const z3::exception&) {
    return out;
  }
  out.proved = true;
  for (std::size_t i = 0; i < lemmas.size(); ++i) {
    if (kept[i]) out.kept.push_back(lemmas[i]);
  }
  return out;
}

}  // namespace morphcheck::checker
