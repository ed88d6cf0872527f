// Shape and trace files that are not text, not files or far too big
// (issue 10, items 6, 7 and 8): a clear message with the position, exit 2,
// and never a hang on /dev/zero or a FIFO.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "morphcheck-shape 1\n";

TEST(InputFiles, ShapeTextMustBeUtf8) {
  const auto file = scratch("latin1.shape");
  write_text(file, kHeader + "name: x\nsequence: B0\nsource: caf\xe9 au lait\n");
  const CommandResult r = run_morphcheck({"shape", file.string(), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file.string() + ":4:12: error: the text is not UTF-8: byte 0xe9\n");
  EXPECT_EQ(r.out, "");
  write_text(file, kHeader + "name: x\nsequence: B0\nsource: caf\xc3\xa9 \xe2\x9c\x93\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string(), "--json"}).exit_code, 0);
  // Overlong encodings and surrogates are not UTF-8 either.
  write_text(file, kHeader + "name: \xc0\xaf\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string()}).err, file.string() + ":2:7: error: the text is not UTF-8: byte 0xc0\n");
  write_text(file, kHeader + "source: \xed\xa0\x80\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string()}).err, file.string() + ":2:9: error: the text is not UTF-8: byte 0xed\n");
}

TEST(InputFiles, ControlBytesInShapeFilesAreRefusedWithTheirPosition) {
  const auto file = scratch("nul.shape");
  write_text(file, kHeader + std::string("na\0me\x1b[2J: x\n", 12));
  const CommandResult r = run_morphcheck({"shape", file.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, file.string() + ":2:3: error: control byte 0x00: only tabs and line breaks may appear in a shape file\n");
  write_text(file, kHeader + "name: x\nsequence: B0\nsource: \x1b]0;title\x07\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string()}).err,
            file.string() + ":4:9: error: control byte 0x1b: only tabs and line breaks may appear in a shape file\n");
  write_text(file, kHeader + "name: x\r\nsequence: B0\rsource: x\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string()}).err,
            file.string() + ":3:13: error: control byte 0x0d: only tabs and line breaks may appear in a shape file\n");
  write_text(file, kHeader + "name: x\r\nsequence:\tB0\r\n");
  EXPECT_EQ(run_morphcheck({"shape", file.string()}).exit_code, 0);
}

TEST(InputFiles, NotARegularFileIsRefused) {
  const CommandResult zero = run_morphcheck({"shape", "/dev/zero"});
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.err, "/dev/zero: error: cannot read the file: not a regular file\n");
  const auto dir = scratch("dir.shape");
  fs::create_directories(dir);
  const CommandResult d = run_morphcheck({"shape", dir.string()});
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_EQ(d.err, dir.string() + ": error: cannot read the file: it is a directory\n");
  const auto fifo = scratch("pipe.shape");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const CommandResult f = run_morphcheck({"shape", fifo.string()});  // would block if it waited for a writer
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_EQ(f.err, fifo.string() + ": error: cannot read the file: not a regular file\n");

  const CommandResult tz = run_morphcheck({"trace", "/dev/zero"});
  EXPECT_EQ(tz.exit_code, 2);
  EXPECT_EQ(tz.err, "morphcheck: error: cannot read trace file '/dev/zero': not a regular file\n");
  const CommandResult td = run_morphcheck({"trace", dir.string()});
  EXPECT_EQ(td.err, "morphcheck: error: cannot read trace file '" + dir.string() + "': it is a directory\n");
  const CommandResult tf = run_morphcheck({"trace", fifo.string()});
  EXPECT_EQ(tf.err, "morphcheck: error: cannot read trace file '" + fifo.string() + "': not a regular file\n");
  const CommandResult missing = run_morphcheck({"trace", scratch("missing.json").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "morphcheck: error: cannot read trace file '" + scratch("missing.json").string() + "': No such file or directory\n");
}

TEST(InputFiles, HugeFilesAreRefusedBeforeTheyAreRead) {
  const auto shape = scratch("huge.shape");
  const auto trace = scratch("huge.json");
  // Sparse files: 17 MiB that take no disk space.
  for (const auto& f : {shape, trace}) {
    write_text(f, "");
    fs::resize_file(f, std::uintmax_t{17} << 20);
  }
  const CommandResult s = run_morphcheck({"shape", shape.string()});
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_EQ(s.err, shape.string() + ": error: cannot read the file: larger than 16 MiB\n");
  const CommandResult t = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_EQ(t.err, "morphcheck: error: cannot read trace file '" + trace.string() + "': larger than 16 MiB\n");
}

}  // namespace
}  // namespace morphcheck::testing
