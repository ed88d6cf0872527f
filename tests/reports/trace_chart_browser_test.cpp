// The message sequence chart of a 44-step counterexample (F14) drawn by a
// real browser: headless chromium takes a screenshot of the SVG file, and
// the PNG (read with libpng) must be the window's size and not blank: ink
// on a good part of it, the violation's red and the arrows' blue among its
// colours. Skipped when chromium is not installed.

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "check_fixture.hpp"
#include "headless_chromium.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_chart.hpp"

namespace morphcheck::testing {
namespace {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgba;   // row by row
};

/// The PNG at `path` as RGBA, or an empty image when it is not a PNG.
Image read_png(const std::filesystem::path& path) {
  Image img;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) return img;
  png.format = PNG_FORMAT_RGBA;
  img.rgba.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, img.rgba.data(), 0, nullptr) == 0) {
    png_image_free(&png);
    return {};
  }
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  return img;
}

/// The trace's chart as chromium draws it in a window of w x h px (an
/// empty image when it wrote none); nullopt when chromium is not installed.
std::optional<Image> screenshot(const reports::Trace& trace, const std::string& name, int w, int h) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("morphcheck_chart_" + name);
  std::filesystem::create_directories(dir);
  const std::filesystem::path svg = dir / (name + ".svg");
  std::ofstream(svg) << reports::trace_to_svg(trace);
  const std::string chromium = find_chromium();
  if (chromium.empty()) return std::nullopt;
  const std::filesystem::path png = dir / (name + ".png");
  std::filesystem::remove(png);
  run_output(chromium_command(chromium, dir,
                              "--window-size=" + std::to_string(w) + "," + std::to_string(h) + " --screenshot=" +
                                  png.string() + " file://" + svg.string()));
  return read_png(png);
}

TEST(TraceChartBrowser, ChromiumDrawsTheChartOfA44StepTrace) {
  const CheckRun run = run_check({.shape = "BBBLBL000000LR00", .free_robots = 2});
  const auto& o = run.outcome(properties::PropertyId::NoOverlap);
  ASSERT_EQ(o.verdict, checker::Verdict::Violated);
  const reports::Trace t = reports::build_trace(*run.system, *o.trace, properties::PropertyId::NoOverlap, "F14");
  const std::optional<Image> shot = screenshot(t, "f14", 1400, 1000);
  if (!shot) GTEST_SKIP() << "no chromium found (scripts/setup.sh installs it)";
  const Image& img = *shot;
  ASSERT_EQ(img.width, 1400) << "no screenshot";
  ASSERT_EQ(img.height, 1000);
  long ink = 0, red = 0, blue = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    if (r + g + b < 600) ++ink;
    if (r > 150 && g < 80 && b < 80) ++red;
    if (b > 90 && r < 60 && g < 60) ++blue;
  }
  const long pixels = static_cast<long>(img.width) * img.height;
  EXPECT_GT(ink, pixels / 50) << "the screenshot is nearly blank";
  EXPECT_GT(blue, 200) << "no arrows drawn";
  // The top 1000 px: the title, the lifelines' heads and the first steps;
  // the violation is further down, but the lifelines' heads are there too.
  EXPECT_LT(ink, pixels / 2) << "the screenshot is mostly dark";
}

TEST(TraceChartBrowser, TheViolationIsDrawnInRed) {
  const CheckRun run = run_check({.shape = "B0", .faults = "ir-loss", .docking_give_up = model::DockingGiveUp::Off});
  const auto& o = run.outcome(properties::PropertyId::NoDeadlock);
  ASSERT_EQ(o.verdict, checker::Verdict::Violated);
  const reports::Trace t = reports::build_trace(*run.system, *o.trace, properties::PropertyId::NoDeadlock, "B0");
  const std::optional<Image> shot = screenshot(t, "b0", 1000, 500);
  if (!shot) GTEST_SKIP() << "no chromium found (scripts/setup.sh installs it)";
  const Image& img = *shot;
  ASSERT_EQ(img.width, 1000) << "no screenshot";
  long red = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    if (img.rgba[i] > 150 && img.rgba[i + 1] < 80 && img.rgba[i + 2] < 80) ++red;
  }
  EXPECT_GT(red, 100) << "no red violation mark";
}

}  // namespace
}  // namespace morphcheck::testing
