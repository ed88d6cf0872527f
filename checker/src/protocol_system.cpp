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

  const ProtocolSystem& sys_;
  model::Decoded decoded_;
};

}  // namespace

ProtocolSystem::ProtocolSystem(const model::AbstractModel& model) : model_(model), evaluator_(model) {}

std::unique_ptr<Expander> ProtocolSystem::make_expander() const { return std::make_unique<ProtocolExpander>(*this); }

}  // namespace morphcheck::checker
