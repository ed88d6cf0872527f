#include "replay_page.hpp"

#include <fmt/format.h>

#include "morphcheck/reports/trace_chart.hpp"
#include "replay_scenario.hpp"

namespace morphcheck::cli {

sim::AnimationSummary replay_page_summary(const sim::ReplayResult& r, const sim::ReplayScenario& sc,
                                          const reports::Trace& trace) {
  sim::AnimationSummary s;
  s.outcome = replay_verdict(r);
  s.facts.push_back(fmt::format("{} of {} trace steps followed{}; world {}", r.steps_followed, sc.steps.size(),
                                sc.loop_start ? fmt::format(" (a lasso from step {})", *sc.loop_start) : "", sc.world));
  switch (r.outcome) {
    case sim::ReplayOutcome::reproduced:
      s.facts.push_back(fmt::format("{} failed at {:.1f} s: {}", r.property, r.failed_at_s.value_or(0.0), r.monitor));
      s.focus_s = r.failed_at_s;
      s.focus_label = fmt::format("{} fails", r.property);
      break;
    case sim::ReplayOutcome::not_reproduced:
      s.facts.push_back("diverged at " + r.expected);   // "step 7: ..."
      s.facts.push_back("physics: " + r.physics);
      s.facts.push_back("world rule: " + r.world_rule);
      s.focus_s = r.diverged_at_s;
      s.focus_label = fmt::format("the run leaves the trace at step {}", r.diverged_step);
      break;
    case sim::ReplayOutcome::error:
      s.facts.push_back("error: " + r.error);
      break;
  }
  for (const std::string& setting : r.settings) s.facts.push_back("setting: " + setting);
  std::vector<reports::ChartNote> notes;
  if (r.outcome == sim::ReplayOutcome::not_reproduced) {
    notes.push_back({r.diverged_step, fmt::format("replay: the run left the trace here at {:.1f} s ({})",
                                                  r.diverged_at_s.value_or(0.0), r.world_rule)});
  }
  s.chart_svg = reports::trace_chart_element(trace, notes);
  return s;
}

}  // namespace morphcheck::cli
