// How long the message sequence chart of a counterexample takes to draw
// (reports/trace_chart.hpp): F14 of docs/findings.md, a 44-step trace of
// nine robots (BBBLBL000000LR00, multiple entries, K = 2, no-overlap). The
// target of issue 29 is at most 100 ms for 40 steps. Run a release build:
//   build/release/bench/chart_bench
#include <benchmark/benchmark.h>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_chart.hpp"

namespace {

using namespace morphcheck;

/// F14's counterexample, built as `check --trace` builds it.
reports::Trace f14_trace() {
  model::Instance inst;
  inst.target = organisms::resolve_shape("BBBLBL000000LR00").tree;
  inst.protocol.strategy = model::Strategy::MultipleEntries;
  inst.free_robots = 2;
  const model::AbstractModel model(inst);
  const checker::ProtocolSystem system(model);
  checker::CheckDef def;
  def.threads = 1;
  const checker::CheckResult result = checker::breadth_first_search(system, def);
  for (const auto& o : result.outcomes) {
    if (o.property == static_cast<int>(properties::PropertyId::NoOverlap) && o.trace) {
      return reports::build_trace(system, *o.trace, properties::PropertyId::NoOverlap, "F14");
    }
  }
  return {};
}

void F14Chart(benchmark::State& state) {
  const reports::Trace trace = f14_trace();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string svg = reports::trace_to_svg(trace);
    bytes = svg.size();
    benchmark::DoNotOptimize(svg.data());
  }
  state.counters["steps"] = static_cast<double>(trace.steps.size());
  state.counters["svg_bytes"] = static_cast<double>(bytes);
}

BENCHMARK(F14Chart)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
