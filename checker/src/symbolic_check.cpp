// The Z3 engine's searches: bounded model checking (an unrolled solver, one
// frame per step, properties asked under assumptions so that the first hit
// is a shortest counterexample), proofs for all K (Spacer on Horn clauses
// over one invariant relation), and the replay of a Z3 path on the explicit
// model, which turns it into the explicit engine's counterexample.

#include <fmt/format.h>

#include <bit>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symbolic.hpp"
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

bool is_step_property(PropertyId p) { return p == PropertyId::NoOverlap || p == PropertyId::LockOnSender; }

struct Collect final : SuccessorVisitor {
  int words;
  std::vector<std::vector<std::uint64_t>> states;
  std::vector<std::uint64_t> labels;
  std::vector<PropertyMask> violations;
  explicit Collect(int w) : words(w) {}
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask v) override {
    states.emplace_back(s, s + words);
    labels.push_back(label);
    violations.push_back(v);
  }
};

/// Walks Z3's path on the explicit model: each step must be one of the
/// explicit successors. Throws std::logic_error (the encodings drifted) if not.
Counterexample replay(const model::AbstractModel& m, const std::vector<SymbolicState>& path, PropertyId p, bool ends_with_step) {
  const ProtocolSystem system(m);
  auto expander = system.make_expander();
  Counterexample cx;
  std::vector<std::uint64_t> state(static_cast<std::size_t>(system.words()));
  system.initial_state(state.data());
  if (symbolic_state(m, state.data()) != path.front()) throw std::logic_error("z3 engine: the path does not start in the initial state");
  cx.states.push_back(state);
  for (std::size_t i = 1; i < path.size(); ++i) {
    Collect succ(system.words());
    expander->expand(cx.states.back().data(), succ);
    const bool last = i + 1 == path.size();
    bool found = false;
    for (std::size_t j = 0; j < succ.states.size() && !found; ++j) {
      if (last && ends_with_step && !(succ.violations[j] & properties::bit(p))) continue;
      if (symbolic_state(m, succ.states[j].data()) != path[i]) continue;
      cx.states.push_back(succ.states[j]);
      cx.labels.push_back(succ.labels[j]);
      found = true;
    }
    if (!found) throw std::logic_error(fmt::format("z3 engine: step {} of the symbolic path is no step of the explicit model", i));
  }
  cx.ends_with_violating_step = ends_with_step;
  if (!ends_with_step) {
    Collect succ(system.words());
    const Expansion e = expander->expand(cx.states.back().data(), succ);
    const bool violated = p == PropertyId::NoDeadlock ? succ.states.empty() && !e.final
                                                      : (e.state_violations & properties::bit(p)) != 0;
    if (!violated) throw std::logic_error("z3 engine: the explicit model does not see the violation at the end of the path");
  }
  return cx;
}

/// A violation BMC found: the path's symbolic states, whether its last
/// step is the violation, and its K.
struct BmcHit {
  std::vector<SymbolicState> path;
  bool step = false;
  int k = 0;
};

/// BMC from the initial state to `depth` steps; K fixed (k > 0) or in
/// [1, kMaxFreeRobots] (k == 0). Returns the properties in `wanted` that it
/// finds violated, with their paths and K. `seconds` bounds each query,
/// `total_seconds` (0: none) all of them together; a property not decided
/// within either is in `unknown`.
std::map<int, BmcHit> bmc(SymbolicEncoding& enc, int k, int depth, PropertyMask wanted, double seconds, PropertyMask& unknown,
                          int& depth_reached, double total_seconds = 0) {
  z3::context& ctx = enc.ctx();
  const auto start = std::chrono::steady_clock::now();
  auto left = [&] { return total_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // Every variable of an unrolled frame is bounded: a site's code lies in
  // its codebook, a counter between 0 and K (there are K free robots; at
  // most kMaxFreeRobots when K is free), so the unrolling is a finite-domain
  // problem. Z3's QF_FD solver bit-blasts it to its incremental SAT solver;
  // on B0 (hardened, K = 2) depth 20 took 1.5 s of CPU where the default
  // arithmetic solver had not finished in 60 s (docs/performance.md, "BMC
  // on the finite-domain solver").
  z3::solver solver(ctx, "QF_FD");
  set_timeout(solver, seconds);
  const int kmax = k > 0 ? k : model::kMaxFreeRobots;
  auto bound = [&](const Frame& f) {
    for (const auto& v : f.site) solver.add(v >= 0 && v < enc.model().site_codes());
    for (const auto& v : f.count) solver.add(v >= 0 && v <= kmax);
    solver.add(f.k >= 1 && f.k <= kmax);
  };
  std::vector<Frame> frames;
  frames.reserve(static_cast<std::size_t>(depth) + 1);  // references to frames stay valid
  frames.push_back(enc.make_frame("f0_"));
  solver.add(enc.rename(enc.initial(), enc.x(), frames[0]));
  bound(frames[0]);  // K <= kMaxFreeRobots when K is free
  if (k > 0) solver.add(frames[0].k == k);
  const z3::expr trans = enc.transition();
  std::map<int, BmcHit> hits;
  auto ask = [&](PropertyId p, const z3::expr& bad, int last_frame, bool step) {
    const int bitn = static_cast<int>(p);
    if (!(wanted & properties::bit(p)) || hits.count(bitn) || (unknown & properties::bit(p))) return;
    if (total_seconds > 0) {
      if (left() <= 0) {
        unknown |= properties::bit(p);
        return;
      }
      set_timeout(solver, seconds > 0 ? std::min(seconds, left()) : left());
    }
    const z3::expr lit = ctx.bool_const(fmt::format("ask_{}_{}_{}", bitn, last_frame, step).c_str());
    solver.add(z3::implies(lit, bad));
    z3::expr_vector assumptions(ctx);
    assumptions.push_back(lit);
    z3::check_result answer = z3::unknown;
    try {
      answer = solver.check(assumptions);
    } catch (const z3::exception&) {
    }
    if (answer == z3::unknown) unknown |= properties::bit(p);  // the time limit: never "no violation"
    if (answer != z3::sat) return;
    auto read_hit = [&] {
      const z3::model mdl = solver.get_model();
      BmcHit hit;
      for (int i = 0; i <= last_frame; ++i) hit.path.push_back(enc.read(mdl, frames[static_cast<std::size_t>(i)]));
      hit.step = step;
      hit.k = mdl.eval(frames[0].k, true).get_numeral_int();
      return hit;
    };
    BmcHit hit = read_hit();
    // K free: this depth is the shortest length over every K searched; of
    // the K that reach it, report the smallest (ask again below the K found).
    while (k == 0 && hit.k > 1) {
      const z3::expr below = ctx.bool_const(fmt::format("below_{}_{}_{}_{}", bitn, last_frame, step, hit.k).c_str());
      solver.add(z3::implies(below, frames[0].k < hit.k));
      z3::expr_vector smaller(ctx);
      smaller.push_back(lit);
      smaller.push_back(below);
      z3::check_result again = z3::unknown;
      try {
        again = solver.check(smaller);
      } catch (const z3::exception&) {
      }
      if (again == z3::unknown) {
        unknown |= properties::bit(p);  // not known to be the smallest K: no verdict from a guess
        return;
      }
      if (again != z3::sat) break;
      hit = read_hit();
    }
    hits.emplace(bitn, std::move(hit));
  };
  for (int d = 0; d <= depth; ++d) {
    depth_reached = d;
    const Frame& f = frames[static_cast<std::size_t>(d)];
    for (int p = 0; p < properties::kPropertyCount; ++p) {
      ask(static_cast<PropertyId>(p), enc.rename(enc.state_bad(static_cast<PropertyId>(p)), enc.x(), f), d, false);
    }
    auto all_found = [&] {
      for (int p = 0; p < properties::kPropertyCount; ++p) {
        if (((wanted >> p) & 1u) && !hits.count(p) && !((unknown >> p) & 1u)) return false;
      }
      return true;
    };
    if (d == depth || all_found()) break;
    frames.push_back(enc.make_frame(fmt::format("f{}_", d + 1)));
    depth_reached = d + 1;  // the step properties are asked on paths of d + 1 steps
    const Frame& g = frames.back();
    bound(g);
    auto step_frame = [&](const z3::expr& e) {
      z3::expr_vector from(ctx), to(ctx);
      for (const auto& v : enc.x().all()) from.push_back(v);
      for (const auto& v : enc.y().all()) from.push_back(v);
      for (const auto& v : f.all()) to.push_back(v);
      for (const auto& v : g.all()) to.push_back(v);
      z3::expr copy = e;
      return copy.substitute(from, to);
    };
    for (PropertyId p : {PropertyId::NoOverlap, PropertyId::LockOnSender}) ask(p, step_frame(enc.step_bad(p)), d + 1, true);
    if (all_found()) break;
    solver.add(step_frame(trans));
  }
  return hits;
}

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

/// Extra Spacer parameters for experiments (docs/performance.md, "Z3
/// engine"): MORPHCHECK_SPACER_PARAMS="spacer.global=true,xform.slice=false".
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

/// The explicit engine at K = 1 .. def.explicit_k on the properties in
/// `open`, within def.time_limit_seconds in all and at most max_states
/// states at each K (0: no limit): each violation it finds, as a path of
/// symbolic states at the first K that has one (the shortest there), for
/// the replay like BMC's.
std::map<int, BmcHit> search_explicitly(const model::AbstractModel& m, const SymbolicDef& def, PropertyMask open,
                                        std::uint64_t max_states, SymbolicStats& zs) {
  const auto start = std::chrono::steady_clock::now();
  std::map<int, BmcHit> found;
  for (int k = 1; k <= std::min(def.explicit_k, model::kMaxFreeRobots) && open; ++k) {
    CheckDef cd = def.explicit_search;
    cd.properties = open;
    cd.stop = def.stop;
    cd.want_traces = true;
    cd.max_states = max_states;
    if (def.time_limit_seconds > 0) {
      const double left = def.time_limit_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0) break;
      cd.time_limit_seconds = left;
    }
    model::Instance inst = m.instance();
    inst.free_robots = k;
    inst.free_cap = 0;
    const model::AbstractModel mk(inst);
    const ProtocolSystem system(mk);
    const CheckResult run = breadth_first_search(system, cd);
    zs.explicit_k_max = k;
    zs.explicit_states += run.stats.states;
    for (const PropertyOutcome& o : run.outcomes) {
      if (o.verdict != Verdict::Violated || !o.trace) continue;
      BmcHit hit;
      for (const auto& s : o.trace->states) hit.path.push_back(symbolic_state(mk, s.data()));
      hit.step = o.trace->ends_with_violating_step;
      hit.k = k;
      found.emplace(o.property, std::move(hit));
      open &= ~properties::bit(static_cast<PropertyId>(o.property));
      ++zs.explicit_found;
    }
    if (!run.exhausted) break;  // a limit: no larger K either
    zs.explicit_k_done = std::max(zs.explicit_k_done, k);
  }
  return found;
}

}  // namespace

SymbolicResult symbolic_check(const model::AbstractModel& m, const SymbolicDef& def) {
  const auto start = std::chrono::steady_clock::now();
  SymbolicEncoding enc(m);
  // An interrupt stops Z3 from outside: a watcher interrupts the context,
  // and the query in progress returns unknown (incomplete).
  std::atomic<bool> done{false};
  std::thread watcher;
  if (def.stop) {
    watcher = std::thread([&] {
      while (!done.load()) {
        if (def.stop->load()) enc.ctx().interrupt();  // again and again: every later query stops too
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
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
    const SeedStates seeds = def.seed_states > 0 ? explicit_seeds(m, def.seed_k, def.seed_states) : SeedStates{};
    zs.seed_seconds = since(seeding);
    zs.seed_k = def.seed_states > 0 ? def.seed_k : 0;
    const auto houdini = std::chrono::steady_clock::now();
    // The invariant serves every property asked: its budget is the
    // per-property limit times their number (with the limit alone, organism
    // 1's Houdini, about 60 s, stopped at --time-limit 60 and every
    // property lost it).
    const double houdini_seconds = def.time_limit_seconds * std::popcount(static_cast<unsigned>(wanted));
    const DomainInvariant dom = find_domain_invariant(enc, houdini_seconds, seeds);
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
      if (!((wanted >> p) & 1u)) continue;
      if (def.stop && def.stop->load()) {
        r.incomplete_reason = "interrupted";
        continue;
      }
      if (dom.inductive && excluded_by(enc, dom, static_cast<PropertyId>(p), def.time_limit_seconds)) {
        // The invariant alone excludes every violation: proved, no Spacer needed.
        verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
        ++zs.proved_by_invariant;
        continue;
      }
      if (dom.inductive && inductive_relative_to(enc, dom, static_cast<PropertyId>(p), def.time_limit_seconds)) {
        // Not excluded by the invariant alone, but inductive relative to it: proved, no Spacer needed.
        verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
        ++zs.proved_by_induction;
        proved.push_back(!enc.state_bad(static_cast<PropertyId>(p)));
        continue;
      }
      if (dom.inductive && def.strengthen) {
        // Lemmas from counterexamples to induction, checked by Z3 (symbolic_strengthen.cpp).
        const auto t = std::chrono::steady_clock::now();
        const PropertyId id = static_cast<PropertyId>(p);
        const Strengthening st = strengthen(enc, dom, proved, id, enc.state_bad(id),
                                            is_step_property(id) ? enc.step_bad(id) : ctx_false(enc), seeds,
                                            def.strengthen_seconds > 0 ? def.strengthen_seconds : def.time_limit_seconds);
        zs.strengthen_seconds += since(t);
        zs.strengthen_ctis += st.ctis;
        zs.strengthen_lemmas_tried += st.lemmas_tried;
        zs.strengthen_queries += st.queries;
        if (st.proved) {
          verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
          ++zs.proved_by_strengthening;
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
    if (to_spacer && def.quick_bmc_depth > 0) {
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
    if (to_spacer && def.explicit_k > 0 && def.quick_explicit_states > 0) search_explicitly_timed(to_spacer, def.quick_explicit_states);
    for (int p = 0; p < properties::kPropertyCount; ++p) {
      if (!((to_spacer >> p) & 1u)) continue;
      if (def.stop && def.stop->load()) {
        r.incomplete_reason = "interrupted";
        continue;
      }
      const auto t = std::chrono::steady_clock::now();
      const SpacerRun run = prove(enc, static_cast<PropertyId>(p), def.spacer_seconds > 0 ? def.spacer_seconds : def.time_limit_seconds, dom);
      zs.spacer_seconds += since(t);
      zs.spacer_max_level = std::max(zs.spacer_max_level, run.max_level);
      const z3::check_result c = run.answer;
      if (c == z3::unsat) ++zs.spacer_proved;
      if (c == z3::sat) ++zs.spacer_refuted;
      if (c == z3::unknown) ++zs.spacer_unknown;
      if (c == z3::unsat) verdicts[static_cast<std::size_t>(p)] = Verdict::Holds;
      if (c == z3::sat) refuted |= PropertyMask{1} << p;
      if (c == z3::unknown) undecided |= PropertyMask{1} << p;
    }
    PropertyMask still_open = 0;  // undecided by Spacer, and no path found by BMC
    if (refuted || undecided) {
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
          if (!found) {
            r.incomplete_reason = fmt::format("violated for some K, but no counterexample with K <= {} within {} steps",
                                              model::kMaxFreeRobots, def.search_depth);
          }
        }
      }
    }
    // Last, the explicit engine again on what is still open, now with no
    // bound on the states (the time limit still holds).
    if (still_open && def.explicit_k > 0 && !(def.stop && def.stop->load())) {
      search_explicitly_timed(still_open, 0);
      for (const auto& [p, hit] : hits) still_open &= ~(PropertyMask{1} << p);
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
