// The encoding's rules at one concrete K as plain terms (symbolic_rules.hpp).
// K is replaced by its value, and so is every variable no rule changes
// (found by a fixpoint: a rule whose guard becomes false changes nothing),
// then Z3's simplifier folds what became constant. The terms are read off
// Z3's expression DAG, sharing what Z3 shares.

#include "morphcheck/checker/symbolic_rules.hpp"

#include <fmt/format.h>

#include <unordered_map>

#include "symbolic_encoding.hpp"

namespace morphcheck::checker {

namespace {

using Op = RuleTerm::Op;

/// Z3 expressions to terms, memoised by Z3's AST id (ids are unique among live expressions only).
class TermBuilder {
 public:
  TermBuilder(z3::context& ctx, SymbolicRules& r, const std::unordered_map<unsigned, int>& var_of) : r_(r), var_of_(var_of), alive_(ctx) {}

  std::uint32_t add(const z3::expr& e) {
    const unsigned id = e.id();
    if (const auto it = memo_.find(id); it != memo_.end()) return it->second;
    const std::uint32_t t = build(e);
    memo_.emplace(id, t);
    alive_.push_back(e);  // Z3 reuses the id of a freed expression: keep each one memoised alive
    return t;
  }

  std::uint32_t constant(std::int64_t v) { return push(RuleTerm{Op::Int, v, {}}); }

 private:
  std::uint32_t push(RuleTerm t) {
    r_.terms.push_back(std::move(t));
    return static_cast<std::uint32_t>(r_.terms.size() - 1);
  }
  std::uint32_t node(Op op, const z3::expr& e) {
    RuleTerm t{op, 0, {}};
    for (unsigned i = 0; i < e.num_args(); ++i) t.args.push_back(add(e.arg(i)));
    return push(std::move(t));
  }

  std::uint32_t build(const z3::expr& e) {
    if (e.is_numeral()) {
      std::int64_t v = 0;
      if (!e.is_numeral_i64(v)) throw SymbolicUnsupported("a rule's constant does not fit 64 bits");
      return push(RuleTerm{Op::Int, v, {}});
    }
    if (!e.is_app()) throw SymbolicUnsupported(fmt::format("a rule term Z3 wrote as a quantifier or variable: {}", e.to_string()));
    switch (e.decl().decl_kind()) {
      case Z3_OP_TRUE: return push(RuleTerm{Op::Int, 1, {}});
      case Z3_OP_FALSE: return push(RuleTerm{Op::Int, 0, {}});
      case Z3_OP_UNINTERPRETED: {
        const auto it = var_of_.find(e.id());
        if (e.num_args() != 0 || it == var_of_.end()) throw SymbolicUnsupported(fmt::format("a rule reads {}, not a state variable", e.to_string()));
        return push(RuleTerm{Op::Var, it->second, {}});
      }
      case Z3_OP_AND: return node(Op::And, e);
      case Z3_OP_OR: return node(Op::Or, e);
      case Z3_OP_NOT: return node(Op::Not, e);
      case Z3_OP_ITE: return node(Op::Ite, e);
      case Z3_OP_EQ:
      case Z3_OP_IFF: return node(Op::Eq, e);
      case Z3_OP_XOR: return node(Op::Ne, e);
      case Z3_OP_IMPLIES: {
        const std::uint32_t a = add(e.arg(0));
        const std::uint32_t b = add(e.arg(1));
        const std::uint32_t na = push(RuleTerm{Op::Not, 0, {a}});
        return push(RuleTerm{Op::Or, 0, {na, b}});
      }
      case Z3_OP_DISTINCT: {
        if (e.num_args() == 2) return node(Op::Ne, e);
        RuleTerm all{Op::And, 0, {}};
        for (unsigned i = 0; i < e.num_args(); ++i) {
          for (unsigned j = i + 1; j < e.num_args(); ++j) all.args.push_back(push(RuleTerm{Op::Ne, 0, {add(e.arg(i)), add(e.arg(j))}}));
        }
        return push(std::move(all));
      }
      case Z3_OP_ADD: return node(Op::Add, e);
      case Z3_OP_SUB: return node(Op::Sub, e);
      case Z3_OP_MUL: return node(Op::Mul, e);
      case Z3_OP_UMINUS: return node(Op::Neg, e);
      case Z3_OP_LE: return node(Op::Le, e);
      case Z3_OP_GE: return node(Op::Ge, e);
      case Z3_OP_LT: return node(Op::Lt, e);
      case Z3_OP_GT: return node(Op::Gt, e);
      default:
        throw SymbolicUnsupported(fmt::format("a rule term outside the export's operators: {}", e.decl().name().str()));
    }
  }

  SymbolicRules& r_;
  const std::unordered_map<unsigned, int>& var_of_;
  std::unordered_map<unsigned, std::uint32_t> memo_;
  z3::expr_vector alive_;
};

}  // namespace

SymbolicRules symbolic_rules(const model::AbstractModel& m) {
  if (m.free_cap() > 0) throw SymbolicUnsupported("the rules are for a concrete K, not a capped model");
  SymbolicEncoding enc(m);
  z3::context& ctx = enc.ctx();
  const Frame& x = enc.x();
  const Frame& y = enc.y();

  SymbolicRules r;
  r.sites = static_cast<int>(x.site.size());
  r.counters = static_cast<int>(x.count.size());
  r.k = m.instance().free_robots;
  r.site_codes = m.site_codes();
  r.max_count = m.free_slots();
  r.rules_total = static_cast<int>(enc.rules().size());
  const int vars = r.variables();

  std::vector<z3::expr> xv, yv;
  for (const auto& e : x.site) xv.push_back(e);
  for (const auto& e : x.count) xv.push_back(e);
  for (const auto& e : y.site) yv.push_back(e);
  for (const auto& e : y.count) yv.push_back(e);
  std::unordered_map<unsigned, int> var_of, next_of;
  for (int v = 0; v < vars; ++v) {
    var_of.emplace(xv[static_cast<std::size_t>(v)].id(), v);
    next_of.emplace(yv[static_cast<std::size_t>(v)].id(), v);
  }

  std::vector<std::uint64_t> words(static_cast<std::size_t>(m.words()));
  m.initial_state(words.data());
  r.initial = rule_values(symbolic_state(m, words.data()));

  // Each rule's new values, read off its effect (y_v == rhs for every v).
  struct Raw {
    std::uint32_t index;
    z3::expr guard;
    std::vector<z3::expr> rhs;
  };
  std::vector<Raw> raw;
  for (std::size_t i = 0; i < enc.rules().size(); ++i) {
    const Rule& rule = enc.rules()[i];
    Raw w{static_cast<std::uint32_t>(i), rule.guard, std::vector<z3::expr>(static_cast<std::size_t>(vars), ctx.int_val(0))};
    std::vector<bool> seen(static_cast<std::size_t>(vars), false);
    for (unsigned a = 0; a < rule.effect.num_args(); ++a) {
      const z3::expr eq = rule.effect.arg(a);
      if (!eq.is_eq()) throw SymbolicUnsupported("a rule's effect is not a list of equations");
      const auto it = next_of.find(eq.arg(0).id());
      if (it == next_of.end()) continue;  // K' = K
      w.rhs[static_cast<std::size_t>(it->second)] = eq.arg(1);
      seen[static_cast<std::size_t>(it->second)] = true;
    }
    for (bool s : seen) {
      if (!s) throw SymbolicUnsupported("a rule's effect leaves a variable undefined");
    }
    raw.push_back(std::move(w));
  }

  // Fixpoint: variables no live rule changes are constants.
  r.constant.assign(static_cast<std::size_t>(vars), false);
  std::vector<z3::expr> guards;
  std::vector<std::vector<z3::expr>> rhs;
  z3::expr_vector from(ctx), to(ctx);
  for (;;) {
    from = z3::expr_vector(ctx);
    to = z3::expr_vector(ctx);
    from.push_back(x.k);
    to.push_back(ctx.int_val(r.k));
    for (int v = 0; v < vars; ++v) {
      if (!r.constant[static_cast<std::size_t>(v)]) continue;
      from.push_back(xv[static_cast<std::size_t>(v)]);
      to.push_back(ctx.int_val(r.initial[static_cast<std::size_t>(v)]));
    }
    std::vector<bool> changed(static_cast<std::size_t>(vars), false);
    guards.clear();
    rhs.clear();
    for (Raw& w : raw) {
      z3::expr g = w.guard.substitute(from, to).simplify();
      guards.push_back(g);
      rhs.emplace_back();
      if (g.is_false()) continue;
      for (int v = 0; v < vars; ++v) {
        z3::expr e = w.rhs[static_cast<std::size_t>(v)].substitute(from, to).simplify();
        if (!z3::eq(e, xv[static_cast<std::size_t>(v)]) && !r.constant[static_cast<std::size_t>(v)]) changed[static_cast<std::size_t>(v)] = true;
        rhs.back().push_back(e);
      }
    }
    bool more = false;
    for (int v = 0; v < vars; ++v) {
      if (!changed[static_cast<std::size_t>(v)] && !r.constant[static_cast<std::size_t>(v)]) {
        r.constant[static_cast<std::size_t>(v)] = true;
        more = true;
      }
    }
    if (!more) break;
  }

  // The variables' domains, for deciding whether a step may end the run.
  z3::solver solver(ctx);
  {
    z3::expr_vector counts(ctx);
    for (int v = 0; v < vars; ++v) {
      const z3::expr& e = xv[static_cast<std::size_t>(v)];
      const bool site = v < r.sites;
      solver.add(e >= 0);
      solver.add(site ? e < r.site_codes : e <= r.max_count);
      if (!site) counts.push_back(e);
    }
    if (!counts.empty()) solver.add(z3::sum(counts) <= r.max_count);
    for (int v = 0; v < vars; ++v) {
      if (r.constant[static_cast<std::size_t>(v)]) solver.add(xv[static_cast<std::size_t>(v)] == r.initial[static_cast<std::size_t>(v)]);
    }
  }

  TermBuilder tb(ctx, r, var_of);
  const z3::expr ended = enc.run_ended().substitute(from, to).simplify();
  r.run_ended = tb.add(ended);
  for (int p = 0; p < properties::kPropertyCount; ++p) {
    const auto id = static_cast<properties::PropertyId>(p);
    r.state_bad[static_cast<std::size_t>(p)] =
        id == properties::PropertyId::NoDeadlock ? tb.constant(0) : tb.add(enc.state_bad(id).substitute(from, to).simplify());
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (guards[i].is_false()) continue;
    const Rule& rule = enc.rules()[raw[i].index];
    RuleCommand c;
    c.rule = raw[i].index;
    c.guard = tb.add(guards[i]);
    z3::expr_vector post_from(ctx), post_to(ctx);
    for (int v = 0; v < vars; ++v) {
      const z3::expr& e = rhs[i][static_cast<std::size_t>(v)];
      if (r.constant[static_cast<std::size_t>(v)] || z3::eq(e, xv[static_cast<std::size_t>(v)])) continue;
      c.assign.emplace_back(v, tb.add(e));
      post_from.push_back(xv[static_cast<std::size_t>(v)]);
      post_to.push_back(e);
    }
    c.step_violations = rule.step_violations;
    c.step_bad = tb.add(z3::expr(rule.step_bad).substitute(from, to).simplify());
    const z3::expr ends = z3::expr(ended).substitute(post_from, post_to).simplify();
    c.ends = tb.add(ends);
    auto possible = [&](const z3::expr& e) {
      solver.push();
      solver.add(guards[i] && e);
      const bool sat = solver.check() != z3::unsat;
      solver.pop();
      return sat;
    };
    c.may_end = !ends.is_false() && possible(ends);
    c.may_continue = !ends.is_true() && possible(!ends);
    r.commands.push_back(std::move(c));
  }
  return r;
}

std::int64_t evaluate(const SymbolicRules& r, std::uint32_t t, const std::vector<int>& values) {
  const RuleTerm& n = r.terms[t];
  auto arg = [&](std::size_t i) { return evaluate(r, n.args[i], values); };
  switch (n.op) {
    case Op::Int: return n.value;
    case Op::Var: return values[static_cast<std::size_t>(n.value)];
    case Op::Not: return arg(0) == 0;
    case Op::And:
      for (std::size_t i = 0; i < n.args.size(); ++i) {
        if (arg(i) == 0) return 0;
      }
      return 1;
    case Op::Or:
      for (std::size_t i = 0; i < n.args.size(); ++i) {
        if (arg(i) != 0) return 1;
      }
      return 0;
    case Op::Ite: return arg(0) != 0 ? arg(1) : arg(2);
    case Op::Add: {
      std::int64_t s = 0;
      for (std::size_t i = 0; i < n.args.size(); ++i) s += arg(i);
      return s;
    }
    case Op::Sub: {
      std::int64_t s = arg(0);
      for (std::size_t i = 1; i < n.args.size(); ++i) s -= arg(i);
      return s;
    }
    case Op::Mul: {
      std::int64_t s = 1;
      for (std::size_t i = 0; i < n.args.size(); ++i) s *= arg(i);
      return s;
    }
    case Op::Neg: return -arg(0);
    case Op::Eq: return arg(0) == arg(1);
    case Op::Ne: return arg(0) != arg(1);
    case Op::Lt: return arg(0) < arg(1);
    case Op::Le: return arg(0) <= arg(1);
    case Op::Gt: return arg(0) > arg(1);
    case Op::Ge: return arg(0) >= arg(1);
  }
  return 0;
}

std::vector<int> rule_values(const SymbolicState& s) {
  std::vector<int> v = s.site;
  v.insert(v.end(), s.count.begin(), s.count.end());
  return v;
}

SymbolicState rule_state(const SymbolicRules& r, const std::vector<int>& values) {
  SymbolicState s;
  s.site.assign(values.begin(), values.begin() + r.sites);
  s.count.assign(values.begin() + r.sites, values.end());
  return s;
}

std::vector<int> apply(const SymbolicRules& r, const RuleCommand& c, const std::vector<int>& values) {
  std::vector<int> next = values;
  for (const auto& [v, t] : c.assign) next[static_cast<std::size_t>(v)] = static_cast<int>(evaluate(r, t, values));
  return next;
}

}  // namespace morphcheck::checker
