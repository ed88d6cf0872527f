// The message sequence chart of a trace (reports/trace_chart.hpp), read
// back with an XML parser (libxml2, XPath): its lifelines, arrows, the
// crossed-out lost messages, fault marks, the violated property and a
// lasso's bracket. A hand-written trace pins every count; counterexamples
// the checker finds are drawn with one arrow per message of the trace. The
// same picture in a real browser: trace_chart_browser_test.cpp.

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <memory>
#include <set>
#include <string>

#include "chart_queries.hpp"
#include "check_fixture.hpp"
#include "morphcheck/checker/liveness.hpp"
#include "morphcheck/reports/liveness_report.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_chart.hpp"

namespace morphcheck::testing {
namespace {

// B0 with one free robot: the seed recruits, f1 hears it, its MSG-InRange
// is lost, it stalls, the seed hears a stale MSG-InRange from a robot the
// trace does not name; the cycle from step 1 repeats. Written by hand (the
// chart reads the file, not the model), so the counts below are exact.
constexpr const char* kLasso = R"json({
  "format": "morphcheck-trace", "version": 3,
  "configuration": {"shape": "B0", "sequence": "B0", "node_names": ["0", "1"], "strategy": "multiple",
                    "variant": "paper", "free_robots": 1, "faults": "ir-loss,stall", "world": "exclusive",
                    "property": "eventually-assembled"},
  "initial_cells": [{"robot": "0", "x": 0, "y": 0, "heading": "N"}],
  "steps": [
    {"index": 0, "robot": "0", "before": "InOrganism", "after": "Recruitment", "event": "recruitment required",
     "messages": [], "inputs": [{"robot": "0", "event": "decide", "face": "", "after": "Recruitment"}]},
    {"index": 1, "robot": "f1", "before": "Flocking", "after": "LocateBeacon", "event": "heard MSG-Recruitment",
     "messages": [{"kind": "MSG-Recruitment", "sender": "0", "receiver": "f1", "delivered": true, "sender_face": "back"}],
     "inputs": []},
    {"index": 2, "robot": "f1", "before": "LocateBeacon", "after": "Alignment", "event": "beacon <seen> & lost",
     "messages": [{"kind": "MSG-InRange", "sender": "f1", "receiver": "0", "delivered": false, "receiver_face": "back"}],
     "inputs": []},
    {"index": 3, "robot": "f1", "before": "Alignment", "after": "Recover at the approach cell", "event": "stalled",
     "messages": [], "inputs": [], "fault": "stall"},
    {"index": 4, "robot": "0", "before": "Recruitment (back: broadcasting)", "after": "Recruitment (back: broadcasting)",
     "event": "MSG-InRange received",
     "messages": [{"kind": "MSG-InRange", "sender": "a free robot", "receiver": "0", "delivered": true, "receiver_face": "back"}],
     "inputs": [{"robot": "0", "event": "heard-in-range", "face": "back", "after": "Recruitment"}]}
  ],
  "loop_start": 1,
  "violation": "from step 1 a cycle of 4 steps repeats for ever without finishing the shape"
})json";

TEST(TraceChart, AHandWrittenLassoIsDrawnWithEveryMark) {
  const reports::Trace t = reports::trace_from_json(kLasso, "lasso.json");
  const Svg svg(reports::trace_to_svg(t));
  ASSERT_TRUE(svg.ok()) << "not well-formed XML";
  // Robot 0, its back face (it sends and receives there), f1.
  EXPECT_EQ(svg.names("//svg:line[@class='lifeline']/@data-name"), (std::set<std::string>{"0", "0.back", "f1"}));
  EXPECT_EQ(svg.count("//svg:g[@class='step']"), 5);
  EXPECT_EQ(svg.count("//svg:g[starts-with(@class,'message')]"), 3);
  // The lost MSG-InRange: crossed out (two strokes), the only one.
  EXPECT_EQ(svg.count("//svg:g[@class='message lost']"), 1);
  EXPECT_EQ(svg.count("//svg:g[@class='message lost' and @data-kind='MSG-InRange']/svg:g[@class='lost-mark']/svg:line"), 2);
  // The stall, at step 3 only.
  EXPECT_EQ(svg.count("//svg:path[@class='fault']"), 1);
  EXPECT_EQ(svg.count("//svg:g[@data-step='3']/svg:path[@class='fault']"), 1);
  // The stale MSG-InRange comes from a robot the trace does not name.
  EXPECT_EQ(svg.count("//svg:g[@class='message']/svg:text[contains(., 'MSG-InRange from a free robot')]"), 1);
  // State changes: steps 0 to 3 (step 4 leaves the state as it was).
  EXPECT_EQ(svg.count("//svg:g[@class='state']"), 4);
  // The cycle from step 1 to the end, and the property it violates.
  EXPECT_EQ(svg.count("//svg:g[@class='loop']/svg:text[contains(., 'steps 1 to 4')]"), 1);
  EXPECT_EQ(svg.count("//svg:g[@class='violation' and @data-property='eventually-assembled']"), 1);
  // The trace's words, escaped for XML and read back as they were.
  EXPECT_EQ(svg.count("//svg:text[contains(., 'beacon <seen> & lost')]"), 1);
}

TEST(TraceChart, ANoteFramesItsStep) {
  const reports::Trace t = reports::trace_from_json(kLasso, "lasso.json");
  const Svg svg(reports::trace_chart_element(t, {{2, "replay: <the run> left here"}, {9, "beyond the end"}}));
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(svg.count("//svg:g[@class='note']"), 1);   // step 9 does not exist
  EXPECT_EQ(svg.count("//svg:g[@class='note' and @data-step='2']/svg:text[contains(., 'replay: <the run> left here')]"), 1);
}

TEST(TraceChart, ASafetyTraceMarksItsLastStepAndHasNoCycle) {
  reports::Trace t = reports::trace_from_json(kLasso, "lasso.json");
  t.loop_start.reset();
  t.config.property = "no-deadlock";
  t.violation = "no transition is enabled";
  const Svg svg(reports::trace_to_svg(t));
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(svg.count("//svg:g[@class='loop']"), 0);
  EXPECT_EQ(svg.count("//svg:rect[@class='violation-step']"), 1);
  EXPECT_EQ(svg.count("//svg:g[@class='violation' and @data-property='no-deadlock']/svg:text[contains(., 'at step 4')]"), 1);
}

TEST(TraceChart, AFreeRobotThatDocksKeepsItsLifeline) {
  // F14 of docs/findings.md: nine robots, 44 steps, no-overlap. The free
  // robots that dock go on as nodes on their own lifelines, and each robot's
  // faces that recruit get one of their own.
  const CheckRun run = run_check({.shape = "BBBLBL000000LR00", .free_robots = 2,
                                  .properties = checker::PropertyMask{1} << static_cast<int>(properties::PropertyId::NoOverlap)});
  const auto& o = run.outcome(properties::PropertyId::NoOverlap);
  ASSERT_EQ(o.verdict, checker::Verdict::Violated);
  const reports::Trace t = reports::trace_from_json(
      reports::trace_to_json(reports::build_trace(*run.system, *o.trace, properties::PropertyId::NoOverlap, "F14")), "t.json");
  ASSERT_GE(t.steps.size(), 40u);
  const Svg svg(reports::trace_to_svg(t));
  ASSERT_TRUE(svg.ok());
  int messages = 0;
  int lost = 0;
  // The seed and the free robots: every other node is a free robot docked.
  std::set<std::string> robots{"0"};
  const std::set<std::string> nodes(t.config.node_names.begin(), t.config.node_names.end());
  for (const reports::TraceStep& s : t.steps) {
    if (!nodes.contains(s.robot)) robots.insert(s.robot);
    for (const reports::TraceMessage& m : s.messages) {
      ++messages;
      lost += m.delivered ? 0 : 1;
    }
  }
  EXPECT_EQ(svg.count("//svg:g[starts-with(@class,'message')]"), messages);
  EXPECT_EQ(svg.count("//svg:g[@class='message lost']"), lost);
  EXPECT_EQ(svg.count("//svg:g[@class='step']"), static_cast<int>(t.steps.size()));
  // One lifeline per robot, the rest are faces, named ROBOT.FACE.
  const std::set<std::string> lines = svg.names("//svg:line[@class='lifeline']/@data-name");
  std::set<std::string> robot_lines;
  for (const std::string& n : lines) {
    if (n.find('.') == std::string::npos) robot_lines.insert(n);
  }
  EXPECT_EQ(robot_lines, robots);
  EXPECT_TRUE(lines.contains("0.back") && lines.contains("0.left")) << svg.text();
  EXPECT_EQ(svg.count("//svg:g[@class='violation' and @data-property='no-overlap']"), 1);
}

TEST(TraceChart, ALossTraceOfTheCheckerCrossesEveryLostMessage) {
  // organism2, lossy IR, one robot: a deadlock after messages lost.
  // Without the stuck-docking give-up (a lost MSG-DockingReady deadlocks only then).
  const CheckRun run = run_check({.shape = "organism2", .faults = "ir-loss",
                                  .properties = checker::PropertyMask{1} << static_cast<int>(properties::PropertyId::NoDeadlock),
                                  .docking_give_up = model::DockingGiveUp::Off});
  const auto& o = run.outcome(properties::PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, checker::Verdict::Violated);
  const reports::Trace t = reports::build_trace(*run.system, *o.trace, properties::PropertyId::NoDeadlock, "organism2");
  int lost = 0;
  for (const reports::TraceStep& s : t.steps) {
    for (const reports::TraceMessage& m : s.messages) lost += m.delivered ? 0 : 1;
  }
  ASSERT_GE(lost, 1);
  const Svg svg(reports::trace_to_svg(t));
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(svg.count("//svg:g[@class='message lost']/svg:g[@class='lost-mark']"), lost);
}

TEST(TraceChart, AStrongLassoOfTheCheckerIsBracketed) {
  // B0, two robots, lost MSG-DockingReady and the jostle: strongly fair.
  CheckRun run = run_check({.shape = "B0", .free_robots = 2, .faults = "ir-loss:docking-ready,jostle", .max_states = 1});
  checker::LivenessDef what;
  what.fairness = checker::Fairness::Strong;
  const checker::LivenessResult r = checker::check_liveness(*run.system, checker::CheckDef{}, what);
  const checker::LivenessOutcome* lasso = nullptr;
  for (const auto& o : r.outcomes) if (o.property == checker::kEventuallyAssembled) lasso = &o;
  ASSERT_TRUE(lasso && lasso->trace && lasso->trace->loop_start);
  const reports::Trace t = reports::build_liveness_trace(*run.system, *lasso, "B0");
  const Svg svg(reports::trace_to_svg(t));
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(svg.count("//svg:g[@class='loop']"), 1);
  EXPECT_EQ(svg.count("//svg:g[@class='violation' and @data-property='eventually-assembled']"), 1);
  EXPECT_EQ(svg.count("//svg:path[@class='fault']"), [&] {
    int n = 0;
    for (const reports::TraceStep& s : t.steps) n += s.fault.empty() ? 0 : 1;
    return n;
  }());
}

}  // namespace
}  // namespace morphcheck::testing
