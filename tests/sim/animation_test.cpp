// Snapshots and the animation page. The page is opened in a real headless
// browser (Debian's chromium), and the test reads back what the page's own
// script computed: the number of frames it parsed and the bodies it drew.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/snapshot.hpp"
#include "headless_chromium.hpp"
#include "scripted_docking.hpp"

namespace morphcheck::sim {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Snapshot, DrawsTheArenaTheBodiesAndTheJoints) {
  scripted::DockingScene scene(42);
  const std::string before = svg_snapshot(take_snapshot(scene.world));
  EXPECT_EQ(before.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(before, "<rect"), 1u + 3u);        // the floor, the socket, two robots
  EXPECT_EQ(count(before, "stroke=\"#1a237e\""), 1u);  // the seed's joint with the socket
  ASSERT_TRUE(scene.run(120.0));
  scene.world.step();  // the controllers see the closed lock
  const std::string after = svg_snapshot(take_snapshot(scene.world));
  EXPECT_EQ(count(after, "stroke=\"#1a237e\""), 2u);
  EXPECT_NE(after.find(state_colour("InOrganism")), std::string::npos);
}

class OddlyNamed final : public RobotController {
 public:
  ControlOutput control(const ControlInput&) override {
    ControlOutput out;
    out.state = "<b>\"odd\"</script>\\";
    return out;
  }
};

TEST(Animation, StateNamesCannotBreakThePage) {
  World world(default_sim_def(), 1);
  world.add_robot(Pose{}, std::make_unique<OddlyNamed>());
  AnimationRecorder recorder(1);
  world.step();
  recorder.capture(world);
  const std::string page = recorder.html("a <title> & more");
  EXPECT_EQ(count(page, "</script>"), 2u);  // the data's and the player's own
  EXPECT_NE(page.find("<title>a &lt;title&gt; &amp; more</title>"), std::string::npos);
  EXPECT_NE(page.find(R"("\u003cb>\"odd\"\u003c/script>\\")"), std::string::npos);
}

using testing::chromium_command;
using testing::find_chromium;
using testing::run_output;

/// A 40-frame page of the docking scene, frames 1 s apart.
AnimationRecorder docking_page() {
  scripted::DockingScene scene(42);
  AnimationRecorder recorder(10);
  recorder.capture(scene.world);
  for (int i = 0; i < 400; ++i) {
    scene.world.step();
    recorder.capture(scene.world);
  }
  return recorder;
}

TEST(Animation, APageThatAHeadlessBrowserPlays) {
  const AnimationRecorder recorder = docking_page();
  ASSERT_EQ(recorder.frames(), 41u);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphcheck_sim_animation_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path page = dir / "run.html";
  recorder.write_html(page.string(), "docking scenario");

  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "no chromium found (apt-get install chromium; scripts/setup.sh installs it): "
                    "the page was written to " << page << " but not opened in a browser";
  }
  const std::string dom = run_output(chromium_command(chromium, dir, "--dump-dom file://" + page.string()));
  ASSERT_FALSE(dom.empty()) << "chromium printed nothing";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"re(<span id="frame-count">(\d+)</span>)re"))) << dom.substr(0, 2000);
  EXPECT_EQ(m[1].str(), "41");
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"re(data-rendered="(\d+)")re")));
  EXPECT_EQ(m[1].str(), "3");
  // With no focus the page opens on the last frame, and the legend lists the run's states.
  EXPECT_NE(dom.find("frame 41 of 41"), std::string::npos);
  EXPECT_NE(dom.find("data-time=\"40.0\""), std::string::npos);
  EXPECT_NE(dom.find("Recruitment"), std::string::npos);
  // '#t=5' opens the frame at 5 s.
  const std::string at5 = run_output(chromium_command(chromium, dir, "--dump-dom 'file://" + page.string() + "#t=5'"));
  ASSERT_TRUE(std::regex_search(at5, m, std::regex(R"re(data-time="([0-9.]+)")re"))) << at5.substr(0, 2000);
  EXPECT_EQ(m[1].str(), "5.0");
  EXPECT_NE(at5.find("frame 6 of 41"), std::string::npos);
}

TEST(Animation, ThePageSaysWhatTheRunCameToAndOpensThere) {
  AnimationRecorder recorder = docking_page();
  AnimationSummary summary;
  summary.outcome = "not reproduced";
  summary.facts = {"diverged at step 6: f2 <aligns>", "world rule: occlusion"};
  summary.focus_s = 12.0;
  summary.focus_label = "the run leaves the trace at step 6";
  summary.chart_svg = "<svg id=\"msc\"></svg>";
  recorder.set_summary(summary);
  const std::string html = recorder.html("summary");
  // Above the picture: the outcome, the divergence and the rule, escaped.
  EXPECT_NE(html.find("<h2 id=\"outcome\">not reproduced</h2>"), std::string::npos);
  EXPECT_NE(html.find("<li>diverged at step 6: f2 &lt;aligns&gt;</li>"), std::string::npos);
  EXPECT_NE(html.find("<li>world rule: occlusion</li>"), std::string::npos);
  EXPECT_LT(html.find("id=\"outcome\""), html.find("<svg id=\"arena\""));
  // The legend, before the picture's end: states, beacons, welds, front bars.
  for (const char* words : {"a lit beacon", "a weld", "the white bar is its front face", "the socket", "id=\"legend-states\""}) {
    EXPECT_LT(html.find(words), html.find("<h2 id=\"chart-heading\"")) << words;
  }
  // The focus in the data, the address's time read by the script, the chart below.
  EXPECT_NE(html.find("\"focus_s\":12.0,\"focus_label\":\"the run leaves the trace at step 6\""), std::string::npos);
  EXPECT_NE(html.find("location.hash"), std::string::npos);
  EXPECT_NE(html.find("w.startsWith('t=')"), std::string::npos);
  EXPECT_NE(html.find("<svg id=\"msc\"></svg>"), std::string::npos);
  EXPECT_NE(html.find("one every 1.0 s of simulated time"), std::string::npos);

  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "no chromium found: the page's text is checked, not its script";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphcheck_sim_animation_focus_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path page = dir / "focus.html";
  recorder.write_html(page.string(), "summary");
  const std::string dom = run_output(chromium_command(chromium, dir, "--dump-dom file://" + page.string()));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"re(data-time="([0-9.]+)")re"))) << dom.substr(0, 2000);
  EXPECT_EQ(m[1].str(), "12.0");
  EXPECT_NE(dom.find("class=\"tick focus\""), std::string::npos);
  // '#t=' wins over the focus.
  const std::string at3 = run_output(chromium_command(chromium, dir, "--dump-dom 'file://" + page.string() + "#t=3.4'"));
  ASSERT_TRUE(std::regex_search(at3, m, std::regex(R"re(data-time="([0-9.]+)")re")));
  EXPECT_EQ(m[1].str(), "3.0");
}

TEST(Animation, MarksAreListedAndTickTheSlider) {
  // The replay's marks (issue 9): a trace step and a lost message.
  scripted::DockingScene scene(42);
  AnimationRecorder recorder(10);
  recorder.capture(scene.world);
  for (int i = 0; i < 100; ++i) {
    scene.world.step();
    recorder.capture(scene.world);
  }
  recorder.set_marks({{2.0, "step 1: f1 <aligned>", {1}, false}, {5.0, "lost (step 2): MSG-DockingReady", {0, 1}, true}});
  const std::string html = recorder.html("marks");
  EXPECT_NE(html.find("\"marks\":[{\"t\":2.0,\"label\":\"step 1: f1 \\u003caligned>\",\"bodies\":[1],\"loss\":false}"),
            std::string::npos)
      << html.substr(0, 600);
  EXPECT_NE(html.find("list=\"marks\""), std::string::npos);
  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "no chromium found: the marks' JSON is checked, not the page";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphcheck_sim_animation_marks_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path page = dir / "marks.html";
  recorder.write_html(page.string(), "marks");
  const std::string dom = run_output(chromium_command(chromium, dir, "--dump-dom file://" + page.string()));
  ASSERT_FALSE(dom.empty()) << "chromium printed nothing";
  EXPECT_NE(dom.find("2.0 s: step 1: f1 &lt;aligned&gt;"), std::string::npos) << dom.substr(0, 3000);
  EXPECT_NE(dom.find("5.0 s: lost (step 2): MSG-DockingReady"), std::string::npos);
  EXPECT_NE(dom.find("<option value=\"2\">"), std::string::npos);   // frame 2 is t = 2.0 s
}

}  // namespace
}  // namespace morphcheck::sim
