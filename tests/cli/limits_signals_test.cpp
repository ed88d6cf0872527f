// Limits and signals on a long check (issue 10, items 10 to 12): the memory
// limit holds the process's peak resident memory, the time limit covers the
// whole run, and the first SIGINT or SIGTERM stops the search like a limit.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

// Organism 2, multiple entries, three competitors and lossy IR: far more
// states than any test waits for; without the stuck-docking give-up a lost
// MSG-DockingReady deadlocks at once, so violations are found early.
const std::vector<std::string> kLong{"check", "organism2", "--strategy", "multiple", "-k", "3", "--faults", "ir-loss",
                                     "--docking-give-up", "off", "-q"};

struct Child {
  pid_t pid = -1;
  std::filesystem::path out;
  std::filesystem::path err;
};

Child spawn(const std::vector<std::string>& args, const std::string& name) {
  Child c{-1, scratch(name + ".out"), scratch(name + ".err")};
  std::vector<std::string> argv_strings{MORPHCHECK_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  c.pid = ::fork();
  if (c.pid == 0) {
    const int out = ::open(c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int err = ::open(c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return c;
}

struct Ended {
  int status = 0;
  long max_rss_kib = 0;
  double seconds = 0;
  std::string out;
  std::string err;
};

Ended wait_for(const Child& c, std::chrono::steady_clock::time_point started) {
  Ended e;
  rusage usage{};
  ::wait4(c.pid, &e.status, 0, &usage);
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  e.max_rss_kib = usage.ru_maxrss;
  e.out = read_text(c.out);
  e.err = read_text(c.err);
  return e;
}

Ended run(const std::vector<std::string>& args, const std::string& name) {
  const auto started = std::chrono::steady_clock::now();
  return wait_for(spawn(args, name), started);
}

int exit_code(const Ended& e) { return WIFEXITED(e.status) ? WEXITSTATUS(e.status) : -1; }

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

/// Waits until the child has printed nothing yet but runs (a fixed pause
/// is enough: the instance takes minutes).
void settle() { std::this_thread::sleep_for(std::chrono::milliseconds(1500)); }

TEST(Limits, MemoryLimitHoldsPeakResidentMemory) {
  for (const long mib : {64L}) {  // the case of issue 10; docs/reliability.md has 32 to 256 MiB
    const Ended e = run(with(kLong, {"--max-memory", std::to_string(mib) + "M"}), "mem");
    EXPECT_EQ(exit_code(e), 1) << e.err;  // violations are found before the limit
    EXPECT_NE(e.out.find("incomplete  (memory limit reached)"), std::string::npos) << e.out;
    // Within 10% of the limit (issue 10 saw +23%).
    EXPECT_LE(e.max_rss_kib, mib * 1024 * 110 / 100) << "peak RSS " << e.max_rss_kib << " KiB for " << mib << " MiB";
  }
}

TEST(Limits, TimeLimitCoversBothStrategies) {
  const Ended e = run({"check", "organism2", "--strategy", "both", "-k", "3", "--faults", "ir-loss", "--docking-give-up",
                       "off", "-q", "--time-limit", "2"},
                      "time");
  EXPECT_EQ(exit_code(e), 1) << e.err;
  EXPECT_LT(e.seconds, 3.5);  // one budget of 2 s, plus start-up and the reports
  EXPECT_NE(e.out.find("single entry"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("multiple entry"), std::string::npos) << e.out;
}

TEST(Signals, FirstSignalStopsLikeALimitWithStatisticsAndTrace) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto trace = scratch("sig.json");
    std::filesystem::remove(trace);
    const auto started = std::chrono::steady_clock::now();
    const Child c = spawn(with(kLong, {"--trace", trace.string()}), "sig");
    settle();
    ::kill(c.pid, sig);
    const Ended e = wait_for(c, started);
    ASSERT_TRUE(WIFEXITED(e.status)) << "killed by the first signal";
    EXPECT_EQ(exit_code(e), 1) << e.err;  // violations were already found
    EXPECT_NE(e.out.find("incomplete  (interrupted)"), std::string::npos) << e.out;
    EXPECT_EQ(e.out.find("holds"), std::string::npos) << e.out;
    EXPECT_NE(e.out.find(" states, "), std::string::npos) << e.out;
    EXPECT_NE(e.out.find("written to " + trace.string()), std::string::npos) << e.out;
    EXPECT_TRUE(std::filesystem::is_regular_file(trace));
    EXPECT_NE(e.err.find("morphcheck: interrupted: stopping the search (a second signal ends at once)"),
              std::string::npos) << e.err;
  }
}

TEST(Signals, InterruptedWithoutViolationExitsThree) {
  const auto started = std::chrono::steady_clock::now();
  const Child c = spawn({"check", "organism2", "-k", "3", "--faults", "ir-loss", "-q", "--property", "no-overlap"}, "sig3");
  settle();
  ::kill(c.pid, SIGINT);
  const Ended e = wait_for(c, started);
  EXPECT_EQ(exit_code(e), 3) << e.err;
  EXPECT_NE(e.out.find("no-overlap           incomplete  (interrupted)"), std::string::npos) << e.out;
}

TEST(Signals, SecondSignalEndsAtOnce) {
  // After the first signal the check prints its report and then blocks
  // opening a FIFO nobody reads (the trace): only the second signal, with
  // its default action, can end it then.
  const auto fifo = scratch("never_read.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto started = std::chrono::steady_clock::now();
  const Child c = spawn(with(kLong, {"--trace", fifo.string()}), "sig2");
  settle();
  ::kill(c.pid, SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  int status = 0;
  ASSERT_EQ(::waitpid(c.pid, &status, WNOHANG), 0) << "ended before the second signal";
  ::kill(c.pid, SIGTERM);
  const Ended e = wait_for(c, started);
  ASSERT_TRUE(WIFSIGNALED(e.status)) << e.out;
  EXPECT_EQ(WTERMSIG(e.status), SIGTERM);
  EXPECT_NE(e.out.find("incomplete  (interrupted)"), std::string::npos) << e.out;  // printed before the trace
}

// Issue 27, item 3: a signal during a sweep reports every case (what was
// decided, the rest incomplete), writes the JSON and the JUnit, exits 1 or 3.
TEST(Signals, ASweepStopsWithEveryCaseReported) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto junit = scratch("sweep-sig.xml");
    std::filesystem::remove(junit);
    const auto started = std::chrono::steady_clock::now();
    const Child c = spawn({"sweep", "-n", "6", "-k", "2", "--faults", "ir-loss", "--json", "-q", "--junit", junit.string()},
                          "sweep-sig");
    settle();
    ::kill(c.pid, sig);
    const Ended e = wait_for(c, started);
    ASSERT_TRUE(WIFEXITED(e.status)) << "killed by the first signal";
    EXPECT_TRUE(exit_code(e) == 1 || exit_code(e) == 3) << exit_code(e) << e.err;
    const nlohmann::json doc = nlohmann::json::parse(e.out);
    std::size_t interrupted = 0;
    for (const auto& k : doc.at("cases")) {
      interrupted += k.at("reason") == "interrupted";
    }
    EXPECT_EQ(doc.at("cases").size(), 2 * doc.at("matrix").at("shape_count").get<std::size_t>());
    EXPECT_GT(interrupted, 0u);
    EXPECT_NE(read_text(junit).find("<testsuites"), std::string::npos);
  }
}

TEST(Signals, ASimulationStopsWithItsRunReported) {
  const auto started = std::chrono::steady_clock::now();
  const Child c = spawn({"simulate", "--shape", "organism2", "--robots", "30", "--time-limit", "100000", "--cycles", "100", "--json"}, "sim-sig");
  settle();
  ::kill(c.pid, SIGINT);
  const Ended e = wait_for(c, started);
  ASSERT_TRUE(WIFEXITED(e.status)) << "killed by the first signal";
  EXPECT_EQ(exit_code(e), 3) << e.err;
  const nlohmann::json doc = nlohmann::json::parse(e.out);
  EXPECT_EQ(doc.at("interrupted"), true);
  EXPECT_GT(doc.at("simulated_s").get<double>(), 0.0);
  EXPECT_LT(doc.at("simulated_s").get<double>(), 100000.0);
}

// Issue 27, item 5: every engine stops at a small --max-memory as
// incomplete, naming the limit, and is never killed. (How close to the limit
// each peaks is measured, not asserted: docs/reliability.md.)
TEST(Limits, EveryEngineStopsIncompleteAtTheMemoryLimit) {
  const std::vector<std::vector<std::string>> runs{
      kLong,
      with(kLong, {"--reduction", "por"}),
      with(kLong, {"--property", "eventually-assembled"}),
      with(kLong, {"--engine", "z3"}),
      with(kLong, {"--engine", "combined"}),
      {"check", "organism1", "--free-robots", "any", "--variant", "hardened", "-q"},
  };
  for (const auto& args : runs) {
    std::string what;
    for (const auto& a : args) what += a + " ";
    SCOPED_TRACE(what);
    const Ended e = run(with(args, {"--max-memory", "64M"}), "mem-engines");
    ASSERT_TRUE(WIFEXITED(e.status)) << "killed by signal " << WTERMSIG(e.status);
    EXPECT_TRUE(exit_code(e) == 1 || exit_code(e) == 3) << e.out << e.err;  // 1: a violation found before the limit
    EXPECT_NE(e.out.find("incomplete"), std::string::npos) << e.out;
    EXPECT_NE(e.out.find("memory limit reached)"), std::string::npos) << e.out;
    EXPECT_EQ(e.out.find("interrupted"), std::string::npos) << e.out;  // the stop is named as the limit it was
  }
}

TEST(Limits, TheZ3EngineKeepsTheTimeLimit) {
  const Ended e = run(with(kLong, {"--engine", "z3", "--time-limit", "2"}), "z3-time");
  EXPECT_TRUE(exit_code(e) == 1 || exit_code(e) == 3) << e.err;
  EXPECT_LT(e.seconds, 15.0) << e.out;  // 54.5 s before (issue 27): a generous bound for a loaded machine
}

/// Waits at most `seconds` for the child; kills it (and fails) if it is still running then.
Ended wait_at_most(const Child& c, std::chrono::steady_clock::time_point started, double seconds) {
  // waitid with WNOWAIT looks without reaping, so that wait_for still gets the rusage.
  auto ended = [&] {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == c.pid;
  };
  for (int i = 0; i < static_cast<int>(seconds * 10) && !ended(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!ended()) {
    ADD_FAILURE() << "still running " << seconds << " s after the signal";
    ::kill(c.pid, SIGKILL);
  }
  return wait_for(c, started);
}

TEST(Signals, SigintStopsTheZ3Engine) {
  const auto started = std::chrono::steady_clock::now();
  const Child c = spawn(with(kLong, {"--engine", "z3"}), "z3-sig");
  settle();
  ::kill(c.pid, SIGINT);
  const Ended e = wait_at_most(c, started, 20);
  ASSERT_TRUE(WIFEXITED(e.status)) << e.err;
  EXPECT_TRUE(exit_code(e) == 1 || exit_code(e) == 3) << e.err;
  EXPECT_NE(e.out.find("interrupted"), std::string::npos) << e.out;
}

}  // namespace
}  // namespace morphcheck::testing
