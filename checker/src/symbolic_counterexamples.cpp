// The Z3 engine's counterexample searches: bounded model checking (an
// unrolled solver, one frame per step, properties asked under assumptions
// so that the first hit is a shortest counterexample), the explicit engine
// at small K, and the replay of a path on the explicit model, which turns
// it into the explicit engine's counterexample.

#include "symbolic_counterexamples.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"

namespace morphcheck::checker {

using properties::PropertyId;

namespace {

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

}  // namespace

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

std::map<int, BmcHit> bmc(SymbolicEncoding& enc, int k, int depth, PropertyMask wanted, double seconds, PropertyMask& unknown,
                          int& depth_reached, double total_seconds) {
  z3::context& ctx = enc.ctx();
  const auto start = std::chrono::steady_clock::now();
  auto left = [&] { return total_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // Every variable of an unrolled frame is bounded: a site's code lies in
  // its codebook, a counter between 0 and K (there are K free robots; at
  // most kMaxFreeRobots when K is free), so the unrolling is a finite-domain
  // problem. Z3's QF_FD solver bit-blasts it to its incremental SAT solver;
  // on B0 (hardened, K = 2) depth 20 took 1.5 s of CPU where the default
  // arithmetic solver had not finished in 60 s (measured when BMC
  // moved to the finite-domain solver).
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

std::map<int, BmcHit> search_explicitly(const model::AbstractModel& m, const SymbolicDef& def, PropertyMask open,
                                        std::uint64_t max_states, SymbolicStats& zs) {
  const auto start = std::chrono::steady_clock::now();
  std::map<int, BmcHit> found;
  for (int k = 1; k <= std::min(def.explicit_k, model::kMaxFreeRobots) && open; ++k) {
    CheckDef cd = def.explicit_search;
    cd.properties = open;
    cd.stop = def.stop;
    cd.want_traces = true;
    const std::uint64_t asked = def.explicit_search.max_states;  // --max-states (0: none)
    cd.max_states = asked == 0 ? max_states : max_states == 0 ? asked : std::min(asked, max_states);
    if (def.time_limit_seconds > 0) {
      const double left = def.time_limit_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0) break;
      cd.time_limit_seconds = left;
    }
    const model::AbstractModel mk(model::with_free_robots(m.instance(), k));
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

}  // namespace morphcheck::checker
