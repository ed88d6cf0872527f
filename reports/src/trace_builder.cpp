#include "morphcheck/reports/trace_builder.hpp"

#include <algorithm>

#include "trace_step_writer.hpp"

namespace morphcheck::reports {

namespace {

/// Re-expands one state and keeps the core inputs of the successor the
/// counterexample took: the same code path as the search, recording on.
class InputCatcher final : public model::SuccessorSink {
 public:
  InputCatcher(std::uint64_t label, const std::vector<std::uint64_t>& next) : label_(label), next_(next) {}
  bool wants_inputs() const override { return true; }
  void inputs(const std::vector<model::CoreInput>& in) override { pending_ = in; }
  void operator()(const std::uint64_t* words, model::Label label) override {
    if (found_ || label.pack() != label_ || !std::equal(next_.begin(), next_.end(), words)) return;
    found_ = true;
    inputs_ = pending_;
  }
  const std::vector<model::CoreInput>& inputs() const { return inputs_; }

 private:
  std::uint64_t label_;
  const std::vector<std::uint64_t>& next_;
  std::vector<model::CoreInput> pending_;
  std::vector<model::CoreInput> inputs_;
  bool found_ = false;
};

}  // namespace

Trace build_trace(const checker::ProtocolSystem& system, const checker::Counterexample& cx,
                  properties::PropertyId property, const std::string& shape_name) {
  const model::AbstractModel& m = system.model();
  const organisms::Tree& tree = m.instance().target;
  Trace trace;
  TraceConfig& c = trace.config;
  c.shape = shape_name;
  c.sequence = tree.sequence();
  for (organisms::NodeId n = 0; n < tree.size(); ++n) c.node_names.push_back(tree.display_name(n));
  c.strategy = std::string(model::to_string(m.protocol().strategy));
  c.variant = std::string(model::to_string(m.protocol().variant));
  c.mutation = std::string(model::to_string(m.protocol().mutation));
  c.free_robots = m.instance().free_robots;
  c.faults = model::to_string(m.instance().faults);
  c.socket = m.instance().grid.socket;
  c.jostling = m.instance().jostling;
  c.stalled_keep_cell = m.instance().stalled_keep_cell;
  c.world = std::string(model::to_string(m.instance().world));
  c.docking_give_up = std::string(model::to_string(m.instance().docking_give_up));
  c.property = std::string(properties::info(property).name);

  model::Decoded d;
  model::Decoded next;
  m.decode(cx.states.front().data(), d);
  trace.initial_cells = detail::organism_cells(m, d);
  detail::TraceStepWriter writer(m, d);
  for (std::size_t i = 0; i < cx.labels.size(); ++i) {
    m.decode(cx.states[i + 1].data(), next);
    InputCatcher catcher(cx.labels[i], cx.states[i + 1]);
    m.successors(d, m.open_sites(d), catcher);
    trace.steps.push_back(writer.write(static_cast<int>(i), d, cx.labels[i], next, catcher.inputs()));
    d = next;
  }
  // Say why the end of the trace violates the property.
  const properties::Evaluator& eval = system.evaluator();
  if (cx.ends_with_violating_step) {
    model::Decoded src;
    m.decode(cx.states[cx.states.size() - 2].data(), src);
    const model::Label last = model::Label::unpack(cx.labels.back());
    trace.violation = eval.explain(property, src, m.open_sites(src), &last);
  } else {
    trace.violation = eval.explain(property, d, m.open_sites(d), nullptr);
  }
  return trace;
}

}  // namespace morphcheck::reports
