#pragma once
// A counterexample trace as a message sequence chart (SVG): one lifeline
// per robot (a free robot's lifeline goes on as the node it becomes) and
// per organism face that sends, receives or handles an event; each step a
// row, its messages arrows from sender to receiver, a lost message crossed
// out where it was lost, state changes boxed on the lifeline, fault steps
// marked, the violated property at the end and, for a lasso, the cycle
// bracketed. Built from the trace's structured fields only (robot names,
// messages' ends and faces, inputs, `fault`, `becomes`, `loop_start`); the
// English of `event` is shown beside each row, never read.

#include <string>
#include <vector>

#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

/// A standalone SVG document (with an XML declaration).
std::string trace_to_svg(const Trace& trace);

/// A step to point out beside the chart (the replay: where the run left
/// the trace), framed in purple with the words at the row's end.
struct ChartNote {
  int step = 0;
  std::string words;
};

/// The same picture as an <svg> element to inline in an HTML page.
std::string trace_chart_element(const Trace& trace, const std::vector<ChartNote>& notes = {});

}  // namespace morphcheck::reports
