// The Z3 engine: proofs for all K (the invariant, induction relative to it,
// strengthening, Spacer on Horn clauses over one invariant relation), the
// order in which they and the counterexample searches
// (symbolic_counterexamples.cpp) run, and the test facade SymbolicModel.

#include <fmt/format.h>

#include <bit>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "memory_budget.hpp"
#include "symbolic_counterexamples.hpp"
#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

using properties::PropertyId;

SymbolicState symbolic_state(const model::AbstractModel& m, const std::uint64_t* words) {
  model::Decoded d;
  m.decode(words, d);
  SymbolicState s;
  for (std::size_t i = 0; i < m.sites().size(); ++i) s.site.push_back(d.site_code[i]);
  s.count.assign(static_cast<std::size_t>(m.free_codes() - 1), 0);
  for (int i = 0; i < m.free_slots(); ++i) {
    if (d.free_code[static_cast<std::size_t>(i)] != 0) ++s.count[d.free_code[static_cast<std::size_t>(i)] - 1u];
  }
  return s;
}

SymbolicModel::SymbolicModel(const model::AbstractModel& m) : enc_(std::make_unique<SymbolicEncoding>(m)) {}
SymbolicModel::~SymbolicModel() = default;
int SymbolicModel::rules() const { return static_cast<int>(enc_->rules().size()); }

const DomainInvariant& SymbolicModel::invariant() const {
  if (!invariant_) invariant_ = std::make_shared<DomainInvariant>(find_domain_invariant(*enc_, 0));
  return *invariant_;
}
InvariantSummary SymbolicModel::invariant_with_seeds(int seed_k, std::size_t max_states) const {
  const SeedStates seeds = seed_k > 0 ? explicit_seeds(enc_->model(), seed_k, max_states) : SeedStates{};
  const DomainInvariant d = find_domain_invariant(*enc_, 0, seeds);
  InvariantSummary out;
  out.inductive = d.inductive;
  for (const auto& f : d.facts) out.facts.push_back({static_cast<int>(f.kind), f.a, f.b, f.c});
  out.seeds = d.seeds;
  out.seeded_out = d.seeded_out;
  out.queries = d.queries;
  out.rounds = d.rounds;
  return out;
}
bool SymbolicModel::in_domain_invariant(const SymbolicState& s) const { return invariant().holds(s); }
int SymbolicModel::invariant_facts() const {
  return invariant().inductive ? static_cast<int>(invariant().facts.size()) : -1;
}

std::vector<SymbolicState> SymbolicModel::successors(const SymbolicState& s) const {
  z3::solver solver(enc_->ctx());
  solver.add(enc_->equals(enc_->x(), s));
  solver.add(enc_->transition());
  std::vector<SymbolicState> out;
  while (solver.check() == z3::sat) {
    out.push_back(enc_->read(solver.get_model(), enc_->y()));
    solver.add(!enc_->equals(enc_->y(), out.back()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

PropertyMask SymbolicModel::state_violations(const SymbolicState& s) const {
  PropertyMask mask = 0;
  for (int p = 0; p < properties::kPropertyCount; ++p) {
    z3::solver solver(enc_->ctx());
    solver.add(enc_->equals(enc_->x(), s));
    solver.add(enc_->state_bad(static_cast<PropertyId>(p)));
    if (solver.check() == z3::sat) mask |= PropertyMask{1} << p;
  }
  return mask;
}

namespace {

/// Spacer's answer and the deepest level (frame) it opened: 0 when its
/// statistics do not say.
struct SpacerRun {
  z3::check_result answer = z3::unknown;
  int max_level = 0;
};

int spacer_level(z3::fixedpoint& fp) {
  int level = 0;
  try {
    const z3::stats st = fp.statistics();
    for (unsigned i = 0; i < st.size(); ++i) {
      if (st.key(i) == "SPACER max depth" && st.is_uint(i)) level = std::max(level, static_cast<int>(st.uint_value(i)));
    }
  } catch (const z3::exception&) {
  }
  return level;
}

/// Extra Spacer parameters for experiments (docs/z3-engine.md,
/// "Options"): MORPHCHECK_SPACER_PARAMS="spacer.global=true,xform.slice=false".
/// Values true/false or a number; anything else is a symbol.
void experiment_params(z3::params& params) {
  const char* env = std::getenv("MORPHCHECK_SPACER_PARAMS");
  if (!env) return;
  std::string all(env);
  std::size_t at = 0;
  while (at < all.size()) {
    std::size_t end = all.find(',', at);
    if (end == std::string::npos) end = all.size();
    const std::string item = all.substr(at, end - at);
    at = end + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("MORPHCHECK_SPACER_PARAMS: '" + item + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (value == "true" || value == "false") {
      params.set(key.c_str(), value == "true");
    } else if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) {
      params.set(key.c_str(), static_cast<unsigned>(std::stoul(value)));
    } else {
      params.set(key.c_str(), value.c_str());
    }
  }
}

z3::expr ctx_false(SymbolicEncoding& enc) { return enc.ctx().bool_val(false); }

/// Whether no state satisfying the (inductive) invariant violates p, nor
/// any step from one: then p holds in every reachable state, for every K.
bool excluded_by(SymbolicEncoding& enc, const DomainInvariant& dom, PropertyId p, double seconds) {
  z3::context& ctx = enc.ctx();
  z3::solver solver(ctx);
  set_timeout(solver, seconds);
  solver.add(dom.over(enc, enc.x()));
  solver.add(is_step_property(p) ? enc.state_bad(p) || enc.step_bad(p) : enc.state_bad(p));
  try {
    return solver.check() == z3::unsat;
  } catch (const z3::exception&) {
    return false;
  }
}

/// Induction relative to the invariant (1-induction strengthened by it): no
/// initial state violates p, and no step of any command from a state of the
/// invariant that does not violate p leads to one that does (nor, for a step
/// property, violates p itself). Then p holds in every reachable state, for
/// every K. One query per command, like Houdini's.
bool inductive_relative_to(SymbolicEncoding& enc, const DomainInvariant& dom, PropertyId p, double seconds) {
  z3::context& ctx = enc.ctx();
  z3::solver init(ctx);
  set_timeout(init, seconds);
  init.add(enc.initial());
  init.add(enc.state_bad(p));
  z3::solver step(ctx);
  set_timeout(step, seconds);
  step.add(dom.over(enc, enc.x()));
  step.add(!enc.state_bad(p));
  const z3::expr bad_next = enc.rename(enc.state_bad(p), enc.x(), enc.y());
  step.add(is_step_property(p) ? bad_next || enc.step_bad(p) : bad_next);
  try {
    if (init.check() != z3::unsat) return false;
    for (const Rule& r : enc.rules()) {
      step.push();
      step.add(r.guard && r.effect);
      const z3::check_result answer = step.check();
      step.pop();
      if (answer != z3::unsat) return false;
    }
  } catch (const z3::exception&) {
    return false;
  }
  return true;
}

/// Spacer: is a state violating p (or a violating step) reachable for some K >= 1?
/// With an inductive domain invariant the unused counters are replaced by 0
/// (and left out of the invariant relation) and each step is taken only from
/// a state in the invariant: the same reachable states, fewer variables.
SpacerRun prove(SymbolicEncoding& enc, PropertyId p, double seconds, const DomainInvariant& dom) {
  z3::context& ctx = enc.ctx();
  z3::fixedpoint fp(ctx);
  z3::params params(ctx);
  params.set("engine", "spacer");
  if (seconds > 0) params.set("timeout", static_cast<unsigned>(seconds * 1000));
  experiment_params(params);
  fp.set(params);
  // The unused counters, in X and in Y, become 0.
  z3::expr_vector gone(ctx), zeros(ctx), xs(ctx), ys(ctx);
  for (std::size_t c = 0; c < enc.x().count.size(); ++c) {
    if (dom.inductive && dom.code_unused(static_cast<int>(c) + 1)) {
      gone.push_back(enc.x().count[c]);
      gone.push_back(enc.y().count[c]);
      zeros.push_back(ctx.int_val(0));
      zeros.push_back(ctx.int_val(0));
    }
  }
  auto kept = [&](const Frame& f, z3::expr_vector& out) {
    for (const auto& v : f.site) out.push_back(v);
    for (std::size_t c = 0; c < f.count.size(); ++c) {
      if (!(dom.inductive && dom.code_unused(static_cast<int>(c) + 1))) out.push_back(f.count[c]);
    }
    out.push_back(f.k);
  };
  kept(enc.x(), xs);
  kept(enc.y(), ys);
  auto shrunk = [&](const z3::expr& e) {
    z3::expr copy = e;
    return gone.empty() ? copy : copy.substitute(gone, zeros);
  };
  z3::sort_vector sorts(ctx);
  for (unsigned i = 0; i < xs.size(); ++i) sorts.push_back(ctx.int_sort());
  z3::func_decl inv = ctx.function("inv", sorts, ctx.bool_sort());
  z3::func_decl err = ctx.function("err", 0, nullptr, ctx.bool_sort());
  fp.register_relation(inv);
  fp.register_relation(err);
  z3::expr_vector both(ctx);  // (a copy of an expr_vector shares it)
  for (const auto& v : xs) both.push_back(v);
  for (const auto& v : ys) both.push_back(v);
  const z3::expr lemma = shrunk(dom.over(enc, enc.x()));
  z3::expr init_rule = z3::forall(xs, z3::implies(shrunk(enc.initial()), inv(xs)));
  fp.add_rule(init_rule, ctx.str_symbol("init"));
  z3::expr step_rule = z3::forall(both, z3::implies(inv(xs) && lemma && shrunk(enc.transition()), inv(ys)));
  fp.add_rule(step_rule, ctx.str_symbol("step"));
  const z3::expr bad = is_step_property(p) ? enc.state_bad(p) || enc.step_bad(p) : enc.state_bad(p);
  z3::expr err_rule = z3::forall(both, z3::implies(inv(xs) && lemma && shrunk(bad), err()));
  fp.add_rule(err_rule, ctx.str_symbol("bad"));
  z3::expr query = err();
  SpacerRun run;
  try {
    run.answer = fp.query(query);
  } catch (const z3::exception&) {
    run.answer = z3::unknown;  // the time limit ("canceled"), or Spacer gave up
  }
  run.max_level = spacer_level(fp);
  return run;
}

}  // namespace

namespace {

/// Z3's own allocations, bounded by what the memory limit leaves when the
/// engine starts: Z3 knows no budget of ours, and a burst between two looks
/// of the watchdog (cli/run_watchdog.hpp) could pass the limit. Past the
/// bound Z3 fails the query ("max. memory exceeded"), which ends it as
/// unknown. The bound is Z3's global parameter memory_max_size (MiB), read
/// when a context is made: set before the encoding's, cleared after the run.
class Z3MemoryBound {
 public:
  explicit Z3MemoryBound(std::size_t limit) : set_(limit != 0) {
    if (!set_) return;
    const std::size_t now = detail::resident_bytes();
    const std::size_t mib = std::max<std::size_t>(1, (limit > now ? limit - now : 0) >> 20);
    z3::set_param("memory_max_size", std::to_string(mib).c_str());
  }
  ~Z3MemoryBound() {
    if (set_) z3::set_param("memory_max_size", "0");
  }
  Z3MemoryBound(const Z3MemoryBound&) = delete;
  Z3MemoryBound& operator=(const Z3MemoryBound&) = delete;

 private:
  bool set_;
};

}  // namespace

SymbolicResult symbolic_check(const model::AbstractModel& m, const SymbolicDef& def) {
  const auto start = std::chrono::steady_clock::now();
  const Z3MemoryBound memory_bound(def.explicit_search.max_memory_bytes);
  SymbolicEncoding enc(m);
  // An interrupt stops Z3 from outside: a watcher interrupts the context,
  // and the query in progress returns unknown (incomplete).
  // The strengthening or Spacer query of a property another engine has
  // decided meanwhile is interrupted the same way (busy_on: the property
  // being worked on, -1 between them; the mutex keeps an interrupt from
  // landing on the next one).
  std::atomic<bool> done{false};
  std::thread watcher;
  std::mutex busy_mutex;
  int busy_on = -1;
  auto decided_elsewhere = [&](int p) {
    return def.decided_elsewhere != nullptr && ((def.decided_elsewhere->load() >> p) & 1u) != 0;
  };
  if (def.stop || def.decided_elsewhere) {
    watcher = std::thread([&] {
      while (!done.load()) {
        if (def.stop && def.stop->load()) enc.ctx().interrupt();  // again and again: every later query stops too
        {
          const std::lock_guard lock(busy_mutex);
          if (busy_on >= 0 && decided_elsewhere(busy_on)) enc.ctx().interrupt();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  auto set_busy_on = [&](int p) {
    const std::lock_guard lock(busy_mutex);
    busy_on = p;
  };
  auto publish_proof = [&](int p) {
    if (def.proved_out != nullptr) def.proved_out->fetch_or(PropertyMask{1} << p);
  };
  struct Join {
    std::atomic<bool>& done;
    std::thread& t;
    ~Join() {
      done = true;
      if (t.joinable()) t.join();
    }
  } join{done, watcher};
  SymbolicResult out;
  CheckResult& r = out.result;
  r.stats.state_words = m.words();
  SymbolicStats& zs = out.z3;
  zs.variables = static_cast<int>(enc.x().all().size());
  zs.commands = static_cast<int>(enc.rules().size());
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const PropertyMask wanted = def.properties & properties::kAllSafety;
  std::map<int, BmcHit> hits;
  std::vector<Verdict> verdicts(properties::kPropertyCount, Verdict::Incomplete);
  if (def.depth > 0) {
    PropertyMask unknown = 0;
    const auto t = std::chrono::steady_clock::now();
    hits = bmc(enc, m.instance().free_robots, def.depth, wanted, def.time_limit_seconds, unknown, zs.bmc_depth);
    zs.bmc_seconds = since(t);
    zs.bmc_k_min = zs.bmc_k_max = m.instance().free_robots;
    for (int p = 0; p < properties::kPropertyCount; ++p) {
      verdicts[static_cast<std::size_t>(p)] = hits.count(p) ? Verdict::Violated : ((unknown >> p) & 1u) ? Verdict::Incomplete : Verdict::Bounded;
    }
    if (unknown) r.incomplete_reason = "z3 stopped (time limit)";
    r.stats.depth = static_cast<std::uint32_t>(zs.bmc_depth);
  } else {
    out.all_k = true;
    PropertyMask refuted = 0;
    PropertyMask undecided = 0;  // Spacer stopped
    PropertyMask to_spacer = 0;  // not proved by the invariant, induction or strengthening
    const auto seeding = std::chrono::steady_clock::now();
    const SeedStates seeds = def.seed_states > 0 ? explicit_seeds(m, def.seed_k, def.seed_states, def.stop,
                                                                  def.explicit_search.max_memory_bytes)
                                                 : SeedStates{};
    zs.seed_seconds = since(seeding);
    zs.seed_k = def.seed_states > 0 ? def.seed_k : 0;
    const auto houdini = std::chrono::steady_clock::now();
    // The invariant serves every property asked: its budget is the
    // per-property limit times their number (with the limit alone, organism
    // 1's Houdini, about 60 s, stopped at --time-limit 60 and every
    // property lost it).
    const double houdini_seconds = def.time_limit_seconds * std::popcount(static_cast<unsigned>(wanted));
    const DomainInvariant dom = find_domain_invariant(enc, houdini_seconds, seeds, def.stop);
    zs.invariant_seconds = since(houdini);
    zs.invariant_seeds = dom.seeds;
    zs.invariant_seeded_out = dom.seeded_out;
    zs.invariant_queries = dom.queries;
    zs.invariant_rounds = dom.rounds;
    zs.invariant_inductive = dom.inductive;
    zs.invariant_candidates = dom.candidates;
    zs.invariant_facts = static_cast<int>(dom.facts.size());
    zs.excluded_site_codes = dom.count(DomainInvariant::Kind::SiteNot);
    zs.excluded_free_codes = dom.count(DomainInvariant::Kind::CodeUnused);
    // Facts proved invariant (with dom) by induction relative to it or by
    // strengthening: assumed by the later strengthenings.
    std::vector<z3::expr> proved;
    for (int p = 0; p < properties::kPropertyCount; ++p) {
      if (!((wanted >> p) & 1u) || decided_elsewhere(p)) continue;
      if (def.stop && def.stop->load()) {
        r.incomplete_reason = "interrupted";
        continue;
      }
      if (dom.inductive && excluded_by(enc, dom, static_cast<PropertyId>(p), def.time_limit_seconds)) {
        // The invariant alone excludes every violation: proved, no Spacer needed.
        verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
        ++zs.proved_by_invariant;
        publish_proof(p);
        continue;
      }
      if (dom.inductive && inductive_relative_to(enc, dom, static_cast<PropertyId>(p), def.time_limit_seconds)) {
        // Not excluded by the invariant alone, but inductive relative to it: proved, no Spacer needed.
        verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
        ++zs.proved_by_induction;
        publish_proof(p);
        proved.push_back(!enc.state_bad(static_cast<PropertyId>(p)));
        continue;
      }
      if (dom.inductive && def.strengthen) {
        // Lemmas from counterexamples to induction, checked by Z3 (symbolic_strengthen.cpp).
        const auto t = std::chrono::steady_clock::now();
        const PropertyId id = static_cast<PropertyId>(p);
        set_busy_on(p);
        const Strengthening st = strengthen(enc, dom, proved, id, enc.state_bad(id),
                                            is_step_property(id) ? enc.step_bad(id) : ctx_false(enc), seeds,
                                            def.strengthen_seconds > 0 ? def.strengthen_seconds : def.time_limit_seconds);
        set_busy_on(-1);
        zs.strengthen_seconds += since(t);
        zs.strengthen_ctis += st.ctis;
        zs.strengthen_lemmas_tried += st.lemmas_tried;
        zs.strengthen_queries += st.queries;
        if (st.proved) {
          verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
          ++zs.proved_by_strengthening;
          publish_proof(p);
          zs.strengthen_lemmas_kept += static_cast<int>(st.kept.size());
          proved.push_back(!enc.state_bad(id));
          for (const z3::expr& l : st.kept) proved.push_back(l);
          continue;
        }
      }
      to_spacer |= PropertyMask{1} << p;
    }
    // The counterexample searches, before and after Spacer: K = 1 ..
    // kMaxFreeRobots, their statistics added up.
    auto search_all_k = [&](int depth, PropertyMask which, double total_seconds) {
      PropertyMask unknown = 0;
      const auto t = std::chrono::steady_clock::now();
      int reached = 0;
      std::map<int, BmcHit> found = bmc(enc, 0, depth, which, def.time_limit_seconds, unknown, reached, total_seconds);
      zs.bmc_seconds += since(t);
      zs.bmc_depth = std::max(zs.bmc_depth, reached);
      zs.bmc_k_min = 1;
      zs.bmc_k_max = model::kMaxFreeRobots;
      return found;
    };
    // Before Spacer, a short search over what is still open
    // (def.quick_bmc_depth steps): the paper variant's violations on the
    // organisms are 9 steps long, found so in seconds, where Spacer spent
    // its whole time limit without deciding.
    if (to_spacer && def.counterexamples && def.quick_bmc_depth > 0) {
      for (auto& [p, hit] : search_all_k(def.quick_bmc_depth, to_spacer, def.time_limit_seconds)) {
        verdicts[static_cast<std::size_t>(p)] = Verdict::Violated;
        to_spacer &= ~(PropertyMask{1} << p);
        ++zs.bmc_found;
        hits.emplace(p, std::move(hit));
      }
    }
    // Then the explicit engine, a bounded number of states at each K: a
    // violation longer than that BMC is often found at K = 2 in a second
    // (organism 2's 27-step deadlock under the paper's multiple entries,
    // where Spacer and BMC spent their time limits without deciding).
    auto search_explicitly_timed = [&](PropertyMask which, std::uint64_t max_states) {
      const auto t = std::chrono::steady_clock::now();
      for (auto& [p, hit] : search_explicitly(m, def, which, max_states, zs)) {
        verdicts[static_cast<std::size_t>(p)] = Verdict::Violated;
        to_spacer &= ~(PropertyMask{1} << p);
        hits.emplace(p, std::move(hit));
      }
      zs.explicit_seconds += since(t);
    };
    if (to_spacer && def.counterexamples && def.explicit_k > 0 && def.quick_explicit_states > 0) search_explicitly_timed(to_spacer, def.quick_explicit_states);
    for (int p = 0; p < properties::kPropertyCount; ++p) {
      if (!((to_spacer >> p) & 1u) || decided_elsewhere(p)) continue;
      if (def.stop && def.stop->load()) {
        r.incomplete_reason = "interrupted";
        continue;
      }
      const auto t = std::chrono::steady_clock::now();
      set_busy_on(p);
      const SpacerRun run = prove(enc, static_cast<PropertyId>(p), def.spacer_seconds > 0 ? def.spacer_seconds : def.time_limit_seconds, dom);
      set_busy_on(-1);
      zs.spacer_seconds += since(t);
      zs.spacer_max_level = std::max(zs.spacer_max_level, run.max_level);
      const z3::check_result c = run.answer;
      if (c == z3::unsat) ++zs.spacer_proved;
      if (c == z3::sat) ++zs.spacer_refuted;
      if (c == z3::unknown) ++zs.spacer_unknown;
      if (c == z3::unsat) {
        verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
        publish_proof(p);
      }
      if (c == z3::sat) refuted |= PropertyMask{1} << p;
      if (c == z3::unknown) undecided |= PropertyMask{1} << p;
    }
    PropertyMask still_open = 0;  // undecided by Spacer, and no path found by BMC
    PropertyMask traceless = 0;   // refuted by Spacer, and no path found by BMC
    if (!def.counterexamples) {
      // Refuted for some K, with no trace asked for; undecided stays incomplete.
      for (int p = 0; p < properties::kPropertyCount; ++p) {
        if ((refuted >> p) & 1u) verdicts[static_cast<std::size_t>(p)] = Verdict::Violated;
      }
      if (undecided) r.incomplete_reason = "Spacer stopped (time limit, or it gave up)";
    } else if (refuted || undecided) {
      // A concrete counterexample: the shortest over K = 1 .. kMaxFreeRobots,
      // at the smallest K that has one of that length. The properties
      // Spacer left undecided are searched too, within the time limit in
      // all: a path found is a violation like any other (replayed on the
      // explicit model below); none found leaves them incomplete.
      hits.merge(search_all_k(def.search_depth, refuted | undecided, undecided ? def.time_limit_seconds : 0));
      for (int p = 0; p < properties::kPropertyCount; ++p) {
        const bool found = hits.count(p) != 0;
        if ((undecided >> p) & 1u) {
          if (found) {
            verdicts[static_cast<std::size_t>(p)] = Verdict::Violated;
            ++zs.bmc_found;
          } else {
            still_open |= PropertyMask{1} << p;
          }
        } else if ((refuted >> p) & 1u) {
          verdicts[static_cast<std::size_t>(p)] = Verdict::Violated;
          if (!found) traceless |= PropertyMask{1} << p;
        }
      }
    }
    // Last, the explicit engine again on what is still open, and for a
    // counterexample to what Spacer refuted, now with no bound on the
    // states (the time limit still holds).
    if ((still_open | traceless) && def.explicit_k > 0 && !(def.stop && def.stop->load())) {
      search_explicitly_timed(still_open | traceless, 0);
      for (const auto& [p, hit] : hits) {
        still_open &= ~(PropertyMask{1} << p);
        traceless &= ~(PropertyMask{1} << p);
      }
    }
    if (traceless) {
      r.incomplete_reason = fmt::format("violated for some K, but no counterexample with K <= {} within {} steps{}",
                                        model::kMaxFreeRobots, def.search_depth,
                                        def.explicit_k > 0 ? fmt::format(", nor by the explicit engine at K <= {}", def.explicit_k)
                                                           : std::string());
    }
    if (still_open) r.incomplete_reason = "Spacer stopped (time limit, or it gave up)";
  }
  // One trace model: the K of the first violation (the report prints one K).
  for (int p = 0; p < properties::kPropertyCount; ++p) {
    if (!((wanted >> p) & 1u)) continue;
    PropertyOutcome o;
    o.property = p;
    o.verdict = verdicts[static_cast<std::size_t>(p)];
    if (o.verdict == Verdict::Bounded) o.depth = static_cast<std::uint32_t>(def.depth);
    const auto it = hits.find(p);
    if (it != hits.end()) {
      const BmcHit& hit = it->second;
      if (!out.trace_model || out.trace_k == hit.k) {
        if (!out.trace_model) {
          model::Instance inst = m.instance();
          inst.free_robots = hit.k;
          out.trace_model = std::make_shared<model::AbstractModel>(inst);
          out.trace_k = hit.k;
        }
        o.trace = replay(*out.trace_model, hit.path, static_cast<PropertyId>(p), hit.step);
        o.depth = static_cast<std::uint32_t>(o.trace->length());
      } else {
        o.depth = static_cast<std::uint32_t>(hit.path.size() - 1);
      }
    }
    r.outcomes.push_back(std::move(o));
  }
  r.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exhausted = false;
  return out;
}

}  // namespace morphcheck::checker
