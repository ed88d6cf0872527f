// `morphcheck trace FILE --svg OUT` (issue 29): the message sequence chart
// of a trace is written atomically once the trace is accepted, never for a
// refused one; the optional structured fields the chart reads (messages'
// faces, a step's fault) are checked like every other field.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

/// A trace `check` writes (B0 with lossy IR and no give-up: a deadlock, two messages lost).
std::filesystem::path loss_trace() {
  const auto file = scratch("svg_base.json");
  const CommandResult r =
      run_morphcheck({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", file.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  return file;
}

TEST(TraceSvgCli, AnAcceptedTraceIsDrawn) {
  const auto trace = loss_trace();
  const auto svg = scratch("chart.svg");
  std::filesystem::remove(svg);
  const CommandResult r = run_morphcheck({"trace", trace.string(), "--svg", svg.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nverified: "), std::string::npos);
  const std::string text = read_text(svg);
  EXPECT_TRUE(text.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg")) << text.substr(0, 200);
  EXPECT_NE(text.find("class=\"message-sequence-chart\""), std::string::npos);
  EXPECT_NE(text.find("data-property=\"no-deadlock\""), std::string::npos);
  // The trace's messages carry the recruiting face: the arrows end on it.
  const json doc = json::parse(read_text(trace));
  EXPECT_EQ(doc["steps"][1]["messages"][0]["sender_face"], "back") << doc.dump(1);
  EXPECT_NE(text.find("data-name=\"0.back\""), std::string::npos);
}

TEST(TraceSvgCli, ARefusedTraceLeavesNoPicture) {
  json doc = json::parse(read_text(loss_trace()));
  doc["steps"][2]["after"] = "Docking";
  const auto bad = scratch("svg_bad.json");
  write_text(bad, doc.dump());
  const auto svg = scratch("refused.svg");
  std::filesystem::remove(svg);
  const CommandResult r = run_morphcheck({"trace", bad.string(), "--svg", svg.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_FALSE(std::filesystem::exists(svg));
  // --no-verify draws any well-formed file.
  const CommandResult nv = run_morphcheck({"trace", "--no-verify", bad.string(), "--svg", svg.string()});
  EXPECT_EQ(nv.exit_code, 0) << nv.err;
  EXPECT_TRUE(std::filesystem::exists(svg));
}

TEST(TraceSvgCli, TheChartsFieldsAreCheckedLikeTheOthers) {
  const json base = json::parse(read_text(loss_trace()));
  const auto bad = scratch("svg_fields.json");
  auto refused = [&](const json& doc, const std::string& message) {
    write_text(bad, doc.dump());
    const CommandResult r = run_morphcheck({"trace", bad.string()});
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  json doc = base;
  doc["steps"][1]["fault"] = "meteor";
  refused(doc, "/steps/1/fault: unknown word \"meteor\": expected one of \"stall\"");
  doc = base;
  doc["steps"][1]["fault"] = "stall";
  refused(doc, "the fault step 1 is: expected \"\", found \"stall\"");
  doc = base;
  doc["steps"][1]["messages"][0]["sender_face"] = "left";
  refused(doc, "message 0: expected MSG-Recruitment from 0's back face to f1, found MSG-Recruitment from 0's left face to f1");
  doc = base;
  doc["steps"][1]["messages"][0]["sender_face"] = "top";
  refused(doc, "/steps/1/messages/0/sender_face: unknown word \"top\"");
  // A file written before the fields (none of them) is still a run of its model.
  doc = base;
  for (json& s : doc["steps"]) {
    s.erase("fault");
    for (json& m : s["messages"]) {
      m.erase("sender_face");
      m.erase("receiver_face");
    }
  }
  write_text(bad, doc.dump());
  EXPECT_EQ(run_morphcheck({"trace", bad.string()}).exit_code, 0);
}

TEST(TraceSvgCli, AnOutputThatCannotBeWrittenIsBadInput) {
  const auto trace = loss_trace();
  const CommandResult same = run_morphcheck({"trace", trace.string(), "--svg", trace.string()});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("--svg"), std::string::npos) << same.err;
  const auto missing = scratch("no-such-folder") / "chart.svg";
  const CommandResult r = run_morphcheck({"trace", trace.string(), "--svg", missing.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(missing));
}

}  // namespace
}  // namespace morphcheck::testing
