// Option values that CLI11 would wrap or that mean nothing are refused with
// exit 2 and a message naming the option (issue 10, item 9).

#include <gtest/gtest.h>

#include "run_command.hpp"

namespace morphcheck::testing {
namespace {

constexpr const char* kHint = "Run with --help for more information.\n";

void expect_refused(const std::vector<std::string>& args, const std::string& message) {
  const CommandResult r = run_morphcheck(args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, message + "\n" + kHint);
  EXPECT_EQ(r.out, "");
}

TEST(OptionValues, TimeLimitMustBeAFiniteNonNegativeNumber) {
  for (const char* v : {"nan", "inf", "-1", "1e400", ""}) {
    expect_refused({"check", "B0", "-q", "--time-limit", v},
                   std::string("--time-limit: '") + v + "' is not a time limit: expected a number of seconds from 0 to 10000000");
  }
}

TEST(OptionValues, MaxMemoryMustNotWrapOrBeEmpty) {
  expect_refused({"check", "B0", "-q", "--max-memory", "18014398509481985K"},
                 "--max-memory: '18014398509481985K' is not a size: too large");
  expect_refused({"check", "B0", "-q", "--max-memory", "16777216T"}, "--max-memory: '16777216T' is not a size: too large");
  expect_refused({"check", "B0", "-q", "--max-memory", "99999999999999999999"},
                 "--max-memory: '99999999999999999999' is not a size: too large");
  for (const char* v : {"", "-1", "0", "+5M", "5Q"}) {
    expect_refused({"check", "B0", "-q", "--max-memory", v},
                   std::string("--max-memory: '") + v +
                       "' is not a size: expected a positive number with an optional K, M, G or T suffix, e.g. 512M");
  }
}

TEST(OptionValues, MaxStatesMustNotWrap) {
  expect_refused({"check", "B0", "-q", "--max-states", "-1"},
                 "--max-states: '-1' is not a number: expected a whole number from 0 to 18446744073709551615");
  expect_refused({"check", "B0", "-q", "--max-states", "18446744073709551617"},
                 "--max-states: '18446744073709551617' is out of range: expected a whole number from 0 to "
                 "18446744073709551615");
}

TEST(OptionValues, EmptyTraceFileAndEmptyListItemsAreRefused) {
  expect_refused({"check", "B0", "-q", "--trace", ""}, "--trace: expected a value, got an empty string");
  expect_refused({"check", "B0", "-q", "--faults", ",,,"},
                 "--faults: ',,,' has an empty item: expected words separated by single commas");
  expect_refused({"check", "B0", "-q", "--faults", "ir-loss,"},
                 "--faults: 'ir-loss,' has an empty item: expected words separated by single commas");
  expect_refused({"check", "B0", "-q", "--property", ""},
                 "--property: '' has an empty item: expected words separated by single commas");
}

TEST(OptionValues, ShapesMaxRobotsMustBeANumber) {
  expect_refused({"shapes", "--max-robots", "-1"}, "--max-robots: '-1' is not a number: expected a whole number from 1 to 11");
  const CommandResult big = run_morphcheck({"shapes", "--max-robots", "40"});
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_EQ(big.err, "morphcheck: error: --max-robots must be between 1 and 11, got 40\n");
}

TEST(OptionValues, ControlBytesInValuesAreEscaped) {
  expect_refused({"check", "B0", "-q", "--max-memory", "1\x1b[2J\r"},
                 "--max-memory: '1\\x1b[2J\\x0d' is not a size: expected a positive number with an optional K, M, G or "
                 "T suffix, e.g. 512M");
  const CommandResult r = run_morphcheck({"check", "no\x1b]0;pwned\x07", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown shape 'no\\x1b]0;pwned\\x07'"), std::string::npos) << r.err;
}

// Issue 27, item 12: every command reads each kind of value with the same validator.
TEST(OptionValues, EveryCommandRefusesNanAndWrappingNumbers) {
  expect_refused({"sweep", "-n", "2", "-q", "--time-limit", "nan"},
                 "--time-limit: 'nan' is not a time limit: expected a number of seconds from 0 to 10000000");
  for (const std::vector<std::string>& command : {std::vector<std::string>{"simulate", "--shape", "LBLL0000", "--strategy", "single", "--robots", "10"},
                                                 std::vector<std::string>{"replay", "/dev/null"}}) {
    auto args = command;
    args.insert(args.end(), {"--time-limit", "nan"});
    expect_refused(args, "--time-limit: 'nan' is not a time limit: expected a number of seconds from 1 to 1000000");
    args = command;
    args.insert(args.end(), {"--seed", "-1"});
    expect_refused(args, "--seed: '-1' is not a number: expected a whole number from 0 to 18446744073709551615");
  }
  expect_refused({"sweep", "-n", "2", "-q", "--max-states", "-18446744073709551611"},
                 "--max-states: '-18446744073709551611' is not a number: expected a whole number from 0 to 18446744073709551615");
}

TEST(OptionValues, AShardIsTwoWholeNumbersAndNothingElse) {
  for (const char* v : {"1/-1", "1/2x", "1/", "/2", "x", "1/18446744073709551617"}) {
    const CommandResult r = run_morphcheck({"sweep", "-n", "2", "-q", "--shard", v});
    EXPECT_EQ(r.exit_code, 2) << v;
    EXPECT_EQ(r.err, std::string("morphcheck: error: --shard '") + v + "': expected I/N, e.g. 2/4\n") << v;
  }
  const CommandResult r = run_morphcheck({"sweep", "-n", "2", "-q", "--shard", "3/2"});
  EXPECT_EQ(r.err, "morphcheck: error: --shard '3/2': expected 1 <= I <= N <= 4294967296\n");
}

TEST(OptionValues, EmptyFileNamesAndListItemsAreRefusedByEveryCommand) {
  expect_refused({"sweep", "-n", "2", "-q", "--junit", ""}, "--junit: expected a value, got an empty string");
  expect_refused({"merge", "a.json", "--markdown", ""}, "--markdown: expected a value, got an empty string");
  expect_refused({"sweep", "-n", "2", "-q", "--faults", ",,,"},
                 "--faults: ',,,' has an empty item: expected words separated by single commas");
  expect_refused({"simulate", "--shape", "B0", "--faults", ",,,"},
                 "--faults: ',,,' has an empty item: expected words separated by single commas");
  expect_refused({"simulate", "--shape", "B0", "--animate", ""}, "--animate: expected a value, got an empty string");
}

// Issue 27, item 14: an instance the state encoding cannot hold is bad input, refused before any search.
TEST(OptionValues, AnInstanceThatDoesNotFitIsBadInput) {
  const CommandResult r = run_morphcheck({"check", "organism2", "-k", "8", "--faults", "death", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("morphcheck: error: 8 free robots do not fit the state encoding of this instance"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace morphcheck::testing
