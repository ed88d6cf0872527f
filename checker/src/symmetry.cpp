#include "morphcheck/checker/symmetry.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/model/mirror_map.hpp"
#include "symmetry_search.hpp"

namespace morphcheck::checker {

namespace {

constexpr int kMaxWords = 8;

/// Canonicalises each successor before passing it on.
class CanonicalVisitor final : public SuccessorVisitor {
 public:
  CanonicalVisitor(const StateSymmetry& g, int words) : g_(g), words_(words) {}
  void target(SuccessorVisitor& out) { out_ = &out; }
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask step_violations) override {
    canonicalise(g_, words_, s, canonical_.data());
    (*out_)(canonical_.data(), label, step_violations);
  }

 private:
  const StateSymmetry& g_;
  int words_;
  SuccessorVisitor* out_ = nullptr;
  std::array<std::uint64_t, kMaxWords> canonical_{};
};

class QuotientExpander final : public Expander {
 public:
  QuotientExpander(std::unique_ptr<Expander> inner, const StateSymmetry& g, int words)
      : inner_(std::move(inner)), visitor_(g, words) {}
  Expansion expand(const std::uint64_t* state, SuccessorVisitor& visit, PropertyMask undecided) override {
    visitor_.target(visit);
    return inner_->expand(state, visitor_, undecided);
  }

 private:
  std::unique_ptr<Expander> inner_;
  CanonicalVisitor visitor_;
};

class QuotientSystem final : public TransitionSystem {
 public:
  QuotientSystem(const TransitionSystem& inner, const StateSymmetry& g) : inner_(inner), g_(g) {
    if (inner.words() > kMaxWords) throw std::length_error("symmetry reduction: state too wide");
  }
  int words() const override { return inner_.words(); }
  int word_bits(int word) const override { return inner_.word_bits(word); }
  void initial_state(std::uint64_t* out) const override {
    std::array<std::uint64_t, kMaxWords> s{};
    inner_.initial_state(s.data());
    canonicalise(g_, words(), s.data(), out);
  }
  std::unique_ptr<Expander> make_expander() const override {
    return std::make_unique<QuotientExpander>(inner_.make_expander(), g_, words());
  }
  PropertyMask properties() const override { return inner_.properties(); }
  PropertyMask deadlock_property() const override { return inner_.deadlock_property(); }
  std::string reduction_unsupported() const override { return "the symmetry reduction does not combine with partial-order reduction"; }
  bool is_goal(const std::uint64_t* state) const override { return inner_.is_goal(state); }
  std::uint32_t fairness_class(std::uint64_t label) const override { return inner_.fairness_class(label); }
  std::uint32_t round_weight(const std::uint64_t* source, std::uint64_t label, const std::uint64_t* target) const override {
    return inner_.round_weight(source, label, target);
  }

 private:
  const TransitionSystem& inner_;
  const StateSymmetry& g_;
};

class MirrorSymmetry final : public StateSymmetry {
 public:
  explicit MirrorSymmetry(const model::AbstractModel& model) : map_(model) {}
  const model::MirrorMap& map() const { return map_; }
  void apply(const std::uint64_t* state, std::uint64_t* out) const override { map_.apply(state, out); }

 private:
  model::MirrorMap map_;
};

/// Finds, among the successors of a concrete state, the first (in the
/// system's order) whose canonical form is `want` and, for the last step of
/// a step violation, that violates `property` as a step.
class LiftVisitor final : public SuccessorVisitor {
 public:
  LiftVisitor(const StateSymmetry& g, int words, const std::uint64_t* want, PropertyMask need)
      : g_(g), words_(words), want_(want), need_(need) {}
  void operator()(const std::uint64_t* s, std::uint64_t step, PropertyMask step_violations) override {
    if (found) return;
    if ((step_violations & need_) != need_) return;
    std::array<std::uint64_t, kMaxWords> c{};
    canonicalise(g_, words_, s, c.data());
    if (!std::equal(c.begin(), c.begin() + words_, want_)) return;
    found = true;
    label = step;
    state.assign(s, s + words_);
  }
  bool found = false;
  std::uint64_t label = 0;
  std::vector<std::uint64_t> state;

 private:
  const StateSymmetry& g_;
  int words_;
  const std::uint64_t* want_;
  PropertyMask need_;
};

/// The quotient's path C_0 .. C_n as a run c_0 .. c_n of the system with
/// canon(c_i) = C_i: from the initial state, each step is the first
/// concrete step into the next orbit (the automorphism guarantees one).
Counterexample lift(const TransitionSystem& system, const StateSymmetry& g, const Counterexample& quotient,
                    PropertyMask property) {
  const int w = system.words();
  Counterexample out;
  out.ends_with_violating_step = quotient.ends_with_violating_step;
  out.loop_start = quotient.loop_start;
  std::vector<std::uint64_t> current(static_cast<std::size_t>(w));
  system.initial_state(current.data());
  out.states.push_back(current);
  auto expander = system.make_expander();
  for (std::size_t i = 0; i < quotient.labels.size(); ++i) {
    const bool last = i + 1 == quotient.labels.size();
    const PropertyMask need = last && quotient.ends_with_violating_step ? property : 0;
    LiftVisitor visit(g, w, quotient.states[i + 1].data(), need);
    expander->expand(current.data(), visit);
    if (!visit.found) throw std::logic_error("symmetry reduction: a step of the quotient has no concrete step (not an automorphism)");
    out.labels.push_back(visit.label);
    current = visit.state;
    out.states.push_back(current);
  }
  return out;
}

}  // namespace

bool canonicalise(const StateSymmetry& g, int words, const std::uint64_t* state, std::uint64_t* out) {
  std::array<std::uint64_t, kMaxWords> image{};
  g.apply(state, image.data());
  const bool mirrored = std::lexicographical_compare(image.begin(), image.begin() + words, state, state + words);
  std::copy_n(mirrored ? image.data() : state, words, out);
  return mirrored;
}

Counterexample lift_counterexample(const TransitionSystem& system, const StateSymmetry& g, const Counterexample& quotient,
                                   PropertyMask property) {
  return lift(system, g, quotient, property);
}

std::unique_ptr<TransitionSystem> quotient_system(const TransitionSystem& system, const StateSymmetry& g) {
  return std::make_unique<QuotientSystem>(system, g);
}

std::unique_ptr<StateSymmetry> mirror_symmetry(const model::AbstractModel& model, std::string& why_not) {
  auto g = std::make_unique<MirrorSymmetry>(model);
  why_not = g->map().unsupported();
  if (!why_not.empty()) return nullptr;
  return g;
}

namespace detail {

CheckResult search_quotient(const TransitionSystem& system, const CheckDef& def) {
  if (def.reduction) throw std::invalid_argument("the symmetry reduction does not combine with partial-order reduction");
  const StateSymmetry& g = *def.symmetry;
  CheckDef inner = def;
  inner.symmetry = nullptr;
  const auto quotient = quotient_system(system, g);
  CheckResult result = breadth_first_search(*quotient, inner);
  for (PropertyOutcome& o : result.outcomes) {
    if (o.trace) o.trace = lift(system, g, *o.trace, PropertyMask{1} << o.property);
  }
  return result;
}

}  // namespace detail

}  // namespace morphcheck::checker
