// What sweep, merge and replay read and print (issue 27, items 10, 11 and
// 16): control bytes from a file never reach the terminal, every input is
// read through the bounded reader, a --shapes file has at least one shape
// and each once, and the markdown summary carries no raw HTML.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

TEST(ReportsInput, MergeTextEscapesControlBytesFromTheShards) {
  const fs::path shapes = scratch("esc-shapes.txt");
  write_text(shapes, "B0\n");
  const CommandResult sweep =
      run_morphcheck({"sweep", "--shapes", shapes.string(), "--strategy", "multiple", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--json"});
  ASSERT_EQ(sweep.exit_code, 1) << sweep.err;
  json doc = json::parse(sweep.out);
  for (json& c : doc["cases"]) {
    if (c["status"] == "violated") c["reason"] = "\x1b[2Jcleared";
  }
  const fs::path shard = scratch("esc-shard.json");
  write_text(shard, doc.dump());
  const CommandResult r = run_morphcheck({"merge", "--text", shard.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\\x1b[2Jcleared"), std::string::npos) << r.out;
}

TEST(ReportsInput, ReplayTextEscapesControlBytesFromTheTrace) {
  const fs::path trace = scratch("esc-trace.json");
  ASSERT_EQ(run_morphcheck({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", trace.string()}).exit_code, 1);
  json doc = json::parse(read_text(trace));
  for (json& step : doc["steps"]) step["event"] = "\x1b[2J" + step["event"].get<std::string>();
  write_text(trace, doc.dump());
  const CommandResult r = run_morphcheck({"replay", trace.string(), "--time-limit", "60"});
  EXPECT_EQ((r.out + r.err).find('\x1b'), std::string::npos) << r.out << r.err;
}

TEST(ReportsInput, SweepShapesAndMergeInputsMustBeRegularFiles) {
  const fs::path fifo = scratch("shapes.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& input : {std::string("/dev/zero"), fifo.string()}) {
    CommandResult r = run_morphcheck({"sweep", "--shapes", input, "-q"});  // would block or read for ever
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "morphcheck: error: cannot read shapes file '" + input + "': not a regular file\n");
    r = run_morphcheck({"merge", input});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "morphcheck: error: cannot read sweep report '" + input + "': not a regular file\n");
  }
}

TEST(ReportsInput, AShapesFileNeedsAShapeAndEachOnce) {
  const fs::path empty = scratch("empty-shapes.txt");
  write_text(empty, "# nothing\n\n");
  CommandResult r = run_morphcheck({"sweep", "--shapes", empty.string(), "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "morphcheck: error: " + empty.string() + ": no shape in the file (one SHAPE per line, # comments)\n");
  const fs::path twice = scratch("twice-shapes.txt");
  write_text(twice, "B0\nBL00\nB0  # again\n");
  r = run_morphcheck({"sweep", "--shapes", twice.string(), "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "morphcheck: error: " + twice.string() + ":3: the same shape as line 1\n");
}

TEST(ReportsInput, MarkdownCarriesNoRawHtml) {
  const fs::path dir = scratch("md <b>x</b>");
  fs::create_directories(dir);
  const fs::path shapes = dir / "shapes.txt";
  write_text(shapes, "B0\n");
  const fs::path md = scratch("summary.md");
  const CommandResult r = run_morphcheck({"sweep", "--shapes", shapes.string(), "--strategy", "multiple", "--faults", "ir-loss", "--docking-give-up", "off",
                                          "-q", "--markdown", md.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string text = read_text(md);
  EXPECT_EQ(text.find("<b>"), std::string::npos) << text;
  EXPECT_NE(text.find("md &lt;b&gt;x&lt;/b&gt;"), std::string::npos) << text;
}

}  // namespace
}  // namespace morphcheck::testing
