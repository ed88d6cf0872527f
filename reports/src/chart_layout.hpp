#pragma once
// Internal to reports: who is on which lifeline, and what each row of the
// message sequence chart shows (trace_chart.hpp). Pure data, no drawing:
// chart_svg.cpp places and draws it.

#include <string>
#include <vector>

#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports::detail {

struct Lifeline {
  std::string title;      // "0", "f1", or a face: "back"
  std::string subtitle;   // "= robot 1, step 8" for a free robot that docked; the robot of a face
  int robot = -1;         // a face's robot lifeline; -1 for a robot
  std::string face;       // "back", "left", "right" for a face
};

/// One end of a message: a lifeline, or words the trace gives for a
/// robot it does not name ("a free robot", "the newcomer", "the organism").
struct ChartEnd {
  int lifeline = -1;
  std::string unnamed;
};

struct ChartMessage {
  std::string kind;
  ChartEnd from;
  ChartEnd to;
  bool delivered = true;
};

/// An event a robot's core handled in the step (the trace's inputs).
struct ChartInput {
  int lifeline = -1;
  std::string text;
};

struct ChartRow {
  int step = 0;
  int actor = -1;                 // the acting robot's lifeline
  std::string before;
  std::string after;              // the actor's state; a box when it differs from `before`
  std::string event;              // the trace's words, shown beside the row
  std::string fault;              // the trace's `fault`, or "ir-loss"/"bus-loss" for a message it loses
  std::string becomes;            // the node the actor became in this step
  std::vector<ChartMessage> messages;
  std::vector<ChartInput> inputs;
};

struct ChartLayout {
  std::vector<Lifeline> lifelines;   // in drawing order: each robot followed by its faces
  std::vector<ChartRow> rows;
  int loop_start = -1;               // the row the cycle starts at; -1 for no lasso
  std::string property;
  std::string violation;
  std::string title;
};

ChartLayout chart_layout(const Trace& trace);

}  // namespace morphcheck::reports::detail
