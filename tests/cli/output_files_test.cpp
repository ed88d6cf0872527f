// Output files (issue 10, items 1 and 2): the temporary file is created
// exclusively and never through a planted symlink, devices and FIFOs are
// written in place, "-" is stdout, and a file that cannot be written costs
// an exit 2 but never the printed verdicts.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

namespace fs = std::filesystem;

// B0 with lossy IR deadlocks: one counterexample, quickly.
const std::vector<std::string> kViolating{"check", "B0", "--faults", "ir-loss", "--docking-give-up", "off", "-q"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputFiles, PlantedSymlinksAtTheOldTemporaryNamesAreNeverFollowed) {
  const fs::path dir = scratch("symlinks");
  fs::create_directories(dir);
  const fs::path victim = scratch("victim.txt");
  write_text(victim, "precious\n");
  // The names the old code used (FILE.tmp-PID) for a range of PIDs.
  for (int pid = 1; pid < 200; ++pid) fs::create_symlink(victim, dir / ("out.json.tmp-" + std::to_string(pid)));
  const CommandResult r = run_morphcheck(with(kViolating, {"--trace", (dir / "out.json").string()}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(read_text(victim), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.json")));
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "out.json"))["format"], "morphcheck-trace");
  EXPECT_EQ(entries(dir), 200u);  // the 199 links and the trace: no temporary file left
}

TEST(OutputFiles, ASymlinkAtTheTargetIsReplacedNotWrittenThrough) {
  const fs::path dir = scratch("target_link");
  fs::create_directories(dir);
  const fs::path victim = scratch("victim2.txt");
  write_text(victim, "precious\n");
  fs::create_symlink(victim, dir / "out.json");
  EXPECT_EQ(run_morphcheck(with(kViolating, {"--trace", (dir / "out.json").string()})).exit_code, 1);
  EXPECT_EQ(read_text(victim), "precious\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.json")));
}

TEST(OutputFiles, AFifoIsWrittenInPlace) {
  const fs::path fifo = scratch("trace.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  const CommandResult r = run_morphcheck(with(kViolating, {"--trace", fifo.string()}));
  reader.join();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));  // still a FIFO, not replaced by a file
  EXPECT_EQ(nlohmann::json::parse(received)["format"], "morphcheck-trace");
  EXPECT_NE(r.out.find("counterexample to no-deadlock written to " + fifo.string()), std::string::npos) << r.out;
}

TEST(OutputFiles, ACharacterDeviceIsWrittenInPlace) {
  const CommandResult r = run_morphcheck(with(kViolating, {"--trace", "/dev/null"}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFiles, DashIsStandardOutputAfterTheReport) {
  const CommandResult r = run_morphcheck(with(kViolating, {"--json", "--trace", "-"}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // Two JSON documents, the check report first, then the trace.
  const std::size_t split = r.out.find("\n}\n");
  ASSERT_NE(split, std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out.substr(0, split + 3))["format"], "morphcheck-check");
  EXPECT_EQ(nlohmann::json::parse(r.out.substr(split + 3))["format"], "morphcheck-trace");
}

TEST(OutputFiles, AFailedTraceWriteKeepsTheReportAndExitsTwo) {
  const CommandResult r = run_morphcheck({"check", "LLL000", "--json", "-q", "--trace", "/nonexistent/x.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(r.out)["format"], "morphcheck-check");
  EXPECT_EQ(r.err, "morphcheck: error: cannot write /nonexistent/x.json: No such file or directory\n");
}

TEST(OutputFiles, AFailedTraceWriteWithBothStrategiesPrintsBothReports) {
  const CommandResult r = run_morphcheck({"check", "LLL000", "--strategy", "both", "-q", "--trace", "/nonexistent/x.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("single entry"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("multiple entry"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("written to"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "morphcheck: error: cannot write /nonexistent/x.json: No such file or directory\n");
  const CommandResult json = run_morphcheck(
      {"check", "LLL000", "--strategy", "both", "--json", "-q", "--trace", "/nonexistent/x.json"});
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(json.out).size(), 2u);
}

TEST(OutputFiles, ADirectoryIsNoTarget) {
  const CommandResult r = run_morphcheck(with(kViolating, {"--trace", scratch_dir().string()}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "morphcheck: error: cannot write " + scratch_dir().string() + ": it is a directory\n");
}

TEST(OutputFiles, ShapeSvgUsesTheSameWriter) {
  const fs::path dir = scratch("svg");
  fs::create_directories(dir);
  const CommandResult r = run_morphcheck({"shape", "organism2", "--svg", (dir / "o.svg").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir / "o.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(entries(dir), 1u);
  const CommandResult bad = run_morphcheck({"shape", "organism2", "--svg", "/nonexistent/o.svg"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("cannot write /nonexistent/o.svg: No such file or directory"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace morphcheck::testing
