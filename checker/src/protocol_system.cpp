#include "morphcheck/checker/protocol_system.hpp"

namespace morphcheck::checker {

namespace {

class ProtocolExpander final : public Expander {
 public:
  explicit ProtocolExpander(const ProtocolSystem& sys) : sys_(sys) {}

  Expansion expand(const std::uint64_t* state, SuccessorVisitor& visit, PropertyMask undecided) override {
    const model::AbstractModel& m = sys_.model();
    m.decode(state, decoded_);
    const std::uint64_t open = m.open_sites(decoded_);
    Expansion e;
    e.state_violations = sys_.evaluator().state_violations(decoded_, open, undecided);
    Forward forward{sys_.evaluator(), decoded_, open, visit};
    m.successors(decoded_, open, forward);
    // Only a state without successors needs to know whether the run may end
    // there (the model generates none from a final state anyway).
    e.final = forward.count == 0 && (m.complete(decoded_) || m.off_target(decoded_));
    return e;
  }

  // Partial-order reduction (docs/checker.md): the model proposes ample
  // sets (model/partial_order.hpp), best first; the first whose successors
  // are all new (the cycle proviso) is reported instead of every successor.
  Expansion expand_reduced(const std::uint64_t* state, SuccessorVisitor& visit, PropertyMask undecided,
                           const VisitedSet& visited) override {
    const model::AbstractModel& m = sys_.model();
    m.decode(state, decoded_);
    const std::uint64_t open = m.open_sites(decoded_);
    Expansion e;
    e.state_violations = sys_.evaluator().state_violations(decoded_, open, undecided);
    Collect all{sys_.evaluator(), decoded_, open, static_cast<std::size_t>(m.words())};
    m.successors(decoded_, open, all);
    e.final = all.labels.empty() && (m.complete(decoded_) || m.off_target(decoded_));
    sys_.partial_order().candidates(decoded_, open, all.labels, all.states, candidates_);
    const std::vector<int>* chosen = nullptr;
    for (const auto& candidate : candidates_) {
      bool fresh = true;
      for (int i : candidate) {
        if (visited.contains(&all.states[static_cast<std::size_t>(i) * all.w])) { fresh = false; break; }
      }
      if (fresh) { chosen = &candidate; break; }
    }
    if (chosen) {
      e.reduced = true;
      for (int i : *chosen) all.forward(visit, static_cast<std::size_t>(i));
    } else {
      for (std::size_t i = 0; i < all.labels.size(); ++i) all.forward(visit, i);
    }
    return e;
  }

 private:
  struct Forward final : model::SuccessorSink {
    const properties::Evaluator& eval;
    const model::Decoded& d;
    std::uint64_t open;
    SuccessorVisitor& visit;
    Forward(const properties::Evaluator& e, const model::Decoded& dd, std::uint64_t o, SuccessorVisitor& v)
        : eval(e), d(dd), open(o), visit(v) {}
    std::size_t count = 0;
    void operator()(const std::uint64_t* words, model::Label label) override {
      ++count;
      visit(words, label.pack(), eval.step_violations(d, open, label));
    }
  };

  /// Every successor of a state, kept until the ample set is chosen.
  struct Collect final : model::SuccessorSink {
    const properties::Evaluator& eval;
    const model::Decoded& d;
    std::uint64_t open;
    std::size_t w;
    std::vector<model::Label> labels;
    std::vector<std::uint64_t> states;
    std::vector<PropertyMask> violations;
    Collect(const properties::Evaluator& e, const model::Decoded& dd, std::uint64_t o, std::size_t words)
        : eval(e), d(dd), open(o), w(words) {}
    void operator()(const std::uint64_t* words, model::Label label) override {
      labels.push_back(label);
      states.insert(states.end(), words, words + w);
      violations.push_back(eval.step_violations(d, open, label));
    }
    void forward(SuccessorVisitor& visit, std::size_t i) const {
      visit(&states[i * w], labels[i].pack(), violations[i]);
    }
  };

  const ProtocolSystem& sys_;
  model::Decoded decoded_;
  std::vector<std::vector<int>> candidates_;
};

}  // namespace

ProtocolSystem::ProtocolSystem(const model::AbstractModel& model)
    : model_(model), evaluator_(model), partial_order_(model) {}

std::unique_ptr<Expander> ProtocolSystem::make_expander() const { return std::make_unique<ProtocolExpander>(*this); }

}  // namespace morphcheck::checker
