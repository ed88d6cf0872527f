// Outputs that cannot be written (issue 27, items 7, 8, 9, 13 and 16): a
// failed write of standard output or of any output file is exit 2 with a
// message, never 0 or 1 ("violated"); a path that is standard output is
// written through it; every file goes through the same safe writer; and
// no output may overwrite an input or another output.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch_folder(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::create_directories(dir);
  return dir;
}

const std::string kNoSpace = "cannot write standard output: No space left on device";

TEST(OutputErrors, AFullStandardOutputIsExitTwoForEveryCommand) {
  const fs::path trace = scratch("full-stdout-trace.json");
  ASSERT_EQ(run_morphcheck({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", trace.string()}).exit_code, 1);
  const std::vector<std::vector<std::string>> commands{
      {"check", "BB00", "--json", "-q"},
      {"sweep", "-n", "2", "-k", "1", "--json", "-q"},
      {"shape", "organism2"},
      {"trace", trace.string()},
  };
  for (const auto& args : commands) {
    const CommandResult r = run_morphcheck_with_stdout(args, "/dev/full");
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(kNoSpace), std::string::npos) << args[0] << ": " << r.err;
  }
}

TEST(OutputErrors, AClosedStandardOutputIsExitTwo) {
  const CommandResult r = run_morphcheck_with_stdout({"check", "BB00", "--json", "-q"}, "");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write standard output: Bad file descriptor"), std::string::npos) << r.err;
}

TEST(OutputErrors, AClosedStandardOutputNeverSendsTheReportIntoAnOutputFile) {
  const fs::path trace = scratch("closed-stdout-trace.json");
  const CommandResult r = run_morphcheck_with_stdout({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", trace.string()}, "");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(trace)).at("format"), "morphcheck-trace");  // the trace alone
}

TEST(OutputErrors, ATracePathThatIsStandardOutputIsWrittenThroughIt) {
  const fs::path out = scratch("stdout-is-a-file.txt");
  const fs::path link = scratch("stdout-link");
  fs::create_symlink("/proc/self/fd/1", link);
  for (const std::string& target : {std::string("/dev/stdout"), link.string()}) {
    const CommandResult r = run_morphcheck_with_stdout({"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", target}, out.string());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const std::string text = read_text(out);
    EXPECT_NE(text.find("no-deadlock"), std::string::npos) << text;                 // the report
    EXPECT_NE(text.find("\"format\": \"morphcheck-trace\""), std::string::npos) << text;  // then the trace
    EXPECT_TRUE(fs::is_symlink(target)) << target << " was replaced";
  }
}

TEST(OutputErrors, UnwritableOutputsAreExitTwoNeverOne) {
  const fs::path dir = scratch_folder("unwritable");
  const fs::path afile = dir / "afile";
  write_text(afile, "not a folder\n");
  const fs::path shapes = dir / "shapes.txt";
  write_text(shapes, "B0\n");
  const std::vector<std::string> violated{"sweep", "--shapes", shapes.string(), "--strategy", "multiple", "--faults", "ir-loss", "--docking-give-up", "off", "-q"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  CommandResult r = run_morphcheck(with(violated, {"--junit", "/dev/full"}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write /dev/full: No space left on device"), std::string::npos) << r.err;
  r = run_morphcheck(with(violated, {"--traces", afile.string()}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--traces: cannot make the folder " + afile.string()), std::string::npos) << r.err;
  const fs::path shard = dir / "shard.json";
  write_text(shard, run_morphcheck(with(violated, {"--json"})).out);
  r = run_morphcheck({"merge", shard.string(), "--markdown", "/dev/full"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_morphcheck({"simulate", "--shape", "B0", "--robots", "2", "--time-limit", "2", "--svg-at", "1", "--svg-prefix",
                      (afile / "snap").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (afile / "snap").string() + "-1.svg"), std::string::npos) << r.err;
}

TEST(OutputErrors, AnimatePagesAreReplacedNotWrittenThroughASymlink) {
  const fs::path dir = scratch_folder("animate");
  const fs::path victim = dir / "victim.txt";
  write_text(victim, "precious\n");
  const fs::path page = dir / "run.html";
  fs::create_symlink(victim, page);
  const CommandResult r = run_morphcheck({"simulate", "--shape", "B0", "--robots", "2", "--time-limit", "2", "--json",
                                          "--animate", page.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(victim), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(page)));
  EXPECT_NE(read_text(page).find("</html>"), std::string::npos);
}

TEST(OutputErrors, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const fs::path dir = scratch_folder("overlap");
  const fs::path model = dir / "m.pml";
  CommandResult r = run_morphcheck({"export", "B0", "-k", "1", "--promela", model.string(), "--map", model.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--map '" + model.string() + "' is the same file as --promela '" + model.string() +
                       "': one would overwrite the other"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(model));
  const fs::path shape = dir / "i.shape";
  write_text(shape, "morphcheck-shape 1\nname: i\nsequence: B0\n");
  r = run_morphcheck({"check", shape.string(), "--faults", "ir-loss", "--docking-give-up", "off", "-q", "--trace", shape.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trace '" + shape.string() + "' is the input SHAPE"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(shape), "morphcheck-shape 1\nname: i\nsequence: B0\n");
  const fs::path list = dir / "list.txt";
  write_text(list, "B0\n");
  r = run_morphcheck({"sweep", "--shapes", list.string(), "-q", "--junit", list.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(list), "B0\n");
}

}  // namespace
}  // namespace morphcheck::testing
