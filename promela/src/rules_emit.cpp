// The Z3 engine's rules as Promela (docs/promela.md, "From the rules"): one
// process, one loop, one d_step per rule. A d_step is one transition and
// SPIN removes the jump to the end label, so SPIN's states are the
// rules' states, which are the explicit model's (the counter view of its
// sorted free-robot codes is a bijection).

#include "rules_emit.hpp"

#include "comment_text.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "morphcheck/promela/export.hpp"

namespace morphcheck::promela {

namespace detail {

namespace {

using checker::RuleCommand;
using checker::RuleTerm;
using checker::SymbolicRules;
using Op = RuleTerm::Op;
using properties::PropertyId;

std::string property_variable(PropertyId p) {
  std::string name(properties::info(p).name);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

/// Prints terms as fully parenthesised Promela. The arguments of && and ||
/// go cheapest first: SPIN tries every command in every state, and most
/// guards fail at a one-variable test that Z3 may have put last.
class Printer {
 public:
  /// c: C for pan (a c_code function: `now.` before each variable, `?:` for ite) instead of Promela.
  explicit Printer(const SymbolicRules& r, bool c = false) : r_(r), c_(c), size_(r.terms.size(), 0) {}

  /// `rename`: variables read under another name (a temporary holding the old value).
  std::string print(std::uint32_t t, const std::map<int, std::string>& rename = {}) {
    if (rename.empty()) {
      if (const auto it = cache_.find(t); it != cache_.end()) return it->second;
    }
    std::string s = build(t, rename);
    if (rename.empty()) cache_.emplace(t, s);
    return s;
  }

  std::size_t size(std::uint32_t t) {
    if (size_[t] != 0) return size_[t];
    std::size_t n = 1;
    for (std::uint32_t a : r_.terms[t].args) n += size(a);
    return size_[t] = n;
  }

  const std::vector<int>& reads(std::uint32_t t) {
    if (const auto it = reads_.find(t); it != reads_.end()) return it->second;
    std::set<int> vars;
    const RuleTerm& n = r_.terms[t];
    if (n.op == Op::Var) vars.insert(static_cast<int>(n.value));
    for (std::uint32_t a : n.args) {
      const std::vector<int>& sub = reads(a);
      vars.insert(sub.begin(), sub.end());
    }
    return reads_.emplace(t, std::vector<int>(vars.begin(), vars.end())).first->second;
  }

 private:
  std::string build(std::uint32_t t, const std::map<int, std::string>& rename) {
    const RuleTerm& n = r_.terms[t];
    auto arg = [&](std::size_t i) { return print(n.args[i], rename); };
    auto join = [&](const char* op) {
      std::vector<std::uint32_t> args = n.args;
      if (std::string_view(op) == "&&" || std::string_view(op) == "||") {
        std::stable_sort(args.begin(), args.end(), [&](std::uint32_t a, std::uint32_t b) { return size(a) < size(b); });
      }
      std::string s = "(";
      for (std::size_t i = 0; i < args.size(); ++i) s += (i ? fmt::format(" {} ", op) : "") + print(args[i], rename);
      return s + ")";
    };
    switch (n.op) {
      case Op::Int: return n.value < 0 ? fmt::format("(0 - {})", -n.value) : std::to_string(n.value);
      case Op::Var: {
        const int v = static_cast<int>(n.value);
        if (const auto it = rename.find(v); it != rename.end()) return it->second;
        return (c_ ? "now." : "") + rule_variable(r_, v);
      }
      case Op::Not: return "!(" + arg(0) + ")";  // never "!!": SPIN reads that as a channel send
      case Op::And: return join("&&");
      case Op::Or: return join("||");
      case Op::Ite: return fmt::format(fmt::runtime(c_ ? "({} ? {} : {})" : "({} -> {} : {})"), arg(0), arg(1), arg(2));
      case Op::Add: return join("+");
      case Op::Sub: return join("-");
      case Op::Mul: return join("*");
      case Op::Neg: return fmt::format("(0 - {})", arg(0));
      case Op::Eq: return fmt::format("({} == {})", arg(0), arg(1));
      case Op::Ne: return fmt::format("({} != {})", arg(0), arg(1));
      case Op::Lt: return fmt::format("({} < {})", arg(0), arg(1));
      case Op::Le: return fmt::format("({} <= {})", arg(0), arg(1));
      case Op::Gt: return fmt::format("({} > {})", arg(0), arg(1));
      case Op::Ge: return fmt::format("({} >= {})", arg(0), arg(1));
    }
    return "0";
  }

  const SymbolicRules& r_;
  bool c_;
  std::vector<std::size_t> size_;
  std::unordered_map<std::uint32_t, std::string> cache_;
  std::unordered_map<std::uint32_t, std::vector<int>> reads_;
};

bool is_false(const SymbolicRules& r, std::uint32_t t) { return r.terms[t].op == Op::Int && r.terms[t].value == 0; }

/// The body of a d_step: the step's assertions (over the old values), the
/// parallel assignment (ordered so that nothing reads a value already
/// overwritten; a temporary breaks a cycle), the successor's assertions.
std::string body(const SymbolicRules& r, const RuleCommand& c, std::size_t id, properties::PropertyMask props, Printer& pr,
                 int& temps_used) {
  std::string out = fmt::format("printf(\"MC {}\\n\")", id);
  for (PropertyId p : properties::in_mask(props & c.step_violations)) {
    if (is_false(r, c.step_bad)) break;
    out += fmt::format("; if :: {} -> assert({}) :: else fi", pr.print(c.step_bad), property_variable(p));
  }
  // Kahn's order: a variable may be written once no other pending
  // assignment reads it.
  std::vector<std::pair<int, std::uint32_t>> pending = c.assign;
  std::map<int, std::string> rename;
  std::string resets;
  int temps = 0;
  while (!pending.empty()) {
    auto read_by_other = [&](int v) {
      if (rename.count(v) != 0) return false;  // its readers read the temporary
      for (const auto& [w, t] : pending) {
        if (w == v) continue;
        const std::vector<int>& rd = pr.reads(t);
        if (std::binary_search(rd.begin(), rd.end(), v)) return true;
      }
      return false;
    };
    auto it = std::find_if(pending.begin(), pending.end(), [&](const auto& a) { return !read_by_other(a.first); });
    if (it == pending.end()) {
      it = pending.begin();
      const std::string t = fmt::format("t{}", temps++);
      out += fmt::format("; {} = {}", t, rule_variable(r, it->first));
      resets += fmt::format("; {} = 0", t);
      rename.emplace(it->first, t);
    }
    out += fmt::format("; {} = {}", rule_variable(r, it->first), pr.print(it->second, rename));
    pending.erase(it);
  }
  out += resets;
  temps_used = std::max(temps_used, temps);
  // The successor's state properties, where the step writes what they read
  // (otherwise the state before the step already had the same verdict).
  // Each is one C function (the terms are large, and inlined in every
  // command they made pan.c too big to compile): c_code sets mc_v, the
  // assertion names the property. `spin -t` does not run c_code, so a
  // replay prints every step's MC line and asserts nothing; import-trail
  // takes the property from the explicit model.
  for (PropertyId p : properties::in_mask(props)) {
    const std::uint32_t bad = r.state_bad[static_cast<std::size_t>(p)];
    if (is_false(r, bad)) continue;
    const std::vector<int>& rd = pr.reads(bad);
    const bool touched = std::any_of(c.assign.begin(), c.assign.end(),
                                     [&](const auto& a) { return std::binary_search(rd.begin(), rd.end(), a.first); });
    if (touched) {
      out += fmt::format("; c_code {{ now.mc_v = mc_bad_{}(); }}; if :: mc_v -> assert({}) :: else fi; mc_v = 0", property_variable(p),
                         property_variable(p));
    }
  }
  return out;
}

}  // namespace

std::string rule_variable(const SymbolicRules& r, int v) {
  return v < r.sites ? fmt::format("s{}", v) : fmt::format("n{}", v - r.sites + 1);
}

RulesLoop rules_loop(const SymbolicRules& r, properties::PropertyMask props) {
  RulesLoop loop;
  Printer pr(r);
  int temps = 0;
  for (std::size_t id = 0; id < r.commands.size(); ++id) {
    const RuleCommand& c = r.commands[id];
    const std::string guard = pr.print(c.guard);
    const std::string step = body(r, c, id, props, pr, temps);
    const std::string ends = pr.print(c.ends);
    if (c.may_continue && !c.may_end) {
      loop.text += fmt::format("  :: d_step {{ {} -> {} }}\n", guard, step);
    } else if (c.may_end && !c.may_continue) {
      loop.text += fmt::format("  :: d_step {{ {} -> {} }}; goto end_done\n", guard, step);
      ++loop.jumps;
    } else if (c.may_end) {
      loop.text += fmt::format("  :: d_step {{ ({} && !({})) -> {} }}\n", guard, ends, step);
      loop.text += fmt::format("  :: d_step {{ ({} && {}) -> {} }}; goto end_done\n", guard, ends, step);
      ++loop.jumps;
    }
  }
  loop.temps = temps;
  return loop;
}

std::string digest(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}

}  // namespace detail

Export export_promela_rules(const checker::ProtocolSystem& system, const ExportDef& def) {
  using namespace detail;
  const model::AbstractModel& m = system.model();
  if (m.sites().empty()) throw ExportError("the shape has no site to recruit at: nothing to export");
  checker::SymbolicRules r;
  try {
    r = checker::symbolic_rules(m);
  } catch (const checker::SymbolicUnsupported& e) {
    throw ExportError(fmt::format("the rules export needs the Z3 engine's encoding, which refuses this instance: {} "
                                  "(--from tables exports it from a search instead)",
                                  e.what()));
  }
  const bool deadlock = (def.properties & properties::bit(PropertyId::NoDeadlock)) != 0;
  const properties::PropertyMask safety = def.properties & ~properties::bit(PropertyId::NoDeadlock);
  const RulesLoop loop = rules_loop(r, safety);
  if (loop.jumps > 2000) {
    throw ExportError(fmt::format("{} rules may end the run: more jumps out of d_steps than SPIN allows in one process (2048)", loop.jumps));
  }
  const int temps = loop.temps;

  int variables = 0;
  for (int v = 0; v < r.variables(); ++v) variables += !r.constant[static_cast<std::size_t>(v)];
  const char* site_type = r.site_codes <= 256 ? "byte" : "short";
  const char* count_type = r.max_count <= 255 ? "byte" : "short";

  std::string out;
  out += fmt::format("/* morphcheck-promela-rules {}\n", kRulesFormatVersion);
  out += fmt::format("   instance: {}\n", comment_text(def.instance_text));
  out += fmt::format(
      "   Generated by `morphcheck export --promela --from rules` from the Z3 engine's transition system at K = {}\n"
      "   (checker/src/symbolic_encoding.cpp; docs/promela.md, \"From the rules\"): one d_step per rule, nothing\n"
      "   explored. SPIN's full search stores the states `check` stores.\n",
      r.k);
  out += fmt::format("   variables: {} ({} sites, {} free-robot codes; {} never change and are left out); commands: {} "
                     "(of the encoding's {} rules: the others cannot fire at this K); ending the run: {}\n",
                     variables, r.sites, r.counters, r.variables() - variables, r.commands.size(), r.rules_total, loop.jumps);
  out += "   properties:";
  for (PropertyId p : properties::in_mask(def.properties)) out += fmt::format(" {}", properties::info(p).name);
  out += deadlock ? " (no-deadlock: SPIN's invalid end states)\n*/\n\n" : " (no-deadlock not checked: every end state is valid)\n*/\n\n";

  out += "/* Each candidate site's record code (the model's site codebook). */\n";
  for (int v = 0; v < r.sites; ++v) {
    if (!r.constant[static_cast<std::size_t>(v)]) out += fmt::format("{} {} = {};\n", site_type, rule_variable(r, v), r.initial[static_cast<std::size_t>(v)]);
  }
  out += fmt::format("/* How many free robots have each free-robot code (0 .. {}: the model's free slots). */\n", r.max_count);
  for (int v = r.sites; v < r.variables(); ++v) {
    if (!r.constant[static_cast<std::size_t>(v)]) out += fmt::format("{} {} = {};\n", count_type, rule_variable(r, v), r.initial[static_cast<std::size_t>(v)]);
  }
  if (temps > 0) {
    out += "/* Old values kept during a parallel assignment (0 between steps: they add no states). */\n";
    for (int t = 0; t < temps; ++t) out += fmt::format("short t{} = 0;\n", t);
  }
  out += "/* A failed assertion names the property (constants: no states; not hidden, which multi-core pan refuses). */\n";
  for (PropertyId p : properties::in_mask(safety)) out += fmt::format("byte {} = 0;\n", property_variable(p));
  out += "/* Set by a state property's C function during a step, 0 between steps. */\nbyte mc_v = 0;\n";
  {
    Printer c(r, true);
    std::string fns;
    for (PropertyId p : properties::in_mask(safety)) {
      const std::uint32_t bad = r.state_bad[static_cast<std::size_t>(p)];
      if (!is_false(r, bad)) fns += fmt::format("  static int mc_bad_{}(void) {{ return {}; }}\n", property_variable(p), c.print(bad));
    }
    if (!fns.empty()) out += "/* The state properties (the encoding's state_bad), over pan's state `now`. */\nc_code {\n" + fns + "}\n";
  }

  out += "\nactive proctype model() {\n";
  std::string initial;
  for (PropertyId p : properties::in_mask(safety)) {
    if (checker::evaluate(r, r.state_bad[static_cast<std::size_t>(p)], r.initial) != 0) initial += fmt::format("; assert({})", property_variable(p));
  }
  if (!initial.empty()) out += fmt::format("  skip{};\n", initial);
  out += deadlock ? "  do\n" : "end_loop:\n  do\n";
  out += loop.text;
  out += "  od;\nend_done:\n  false\n}\n";

  nlohmann::ordered_json j;
  j["format"] = "morphcheck-promela-rules-map";
  j["version"] = kRulesMapFormatVersion;
  j["promela_version"] = kRulesFormatVersion;
  j["instance"] = def.instance_text;
  j["options"] = nlohmann::json::parse(def.options_json);
  j["k"] = r.k;
  j["digest"] = digest(loop.text);
  nlohmann::json vars = nlohmann::json::array();
  for (int v = 0; v < r.variables(); ++v) {
    if (!r.constant[static_cast<std::size_t>(v)]) vars.push_back(rule_variable(r, v));
  }
  j["variables"] = std::move(vars);
  nlohmann::json commands = nlohmann::json::array();
  for (std::size_t id = 0; id < r.commands.size(); ++id) commands.push_back({{"id", id}, {"rule", r.commands[id].rule}});
  j["commands"] = std::move(commands);

  Export e;
  e.promela = std::move(out);
  e.map_json = j.dump() + "\n";
  e.entries = r.commands.size();
  e.variables = static_cast<std::uint64_t>(variables);
  e.constants = static_cast<std::uint64_t>(r.variables() - variables);
  e.jumps = loop.jumps;
  return e;
}

}  // namespace morphcheck::promela
