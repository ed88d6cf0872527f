// The versioned shape file format: what it accepts, and the position and
// wording of every error.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "morphcheck/organisms/shape_file.hpp"

namespace morphcheck::organisms {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_shape_text(text, "bad.shape");
  } catch (const ShapeFileError& e) {
    return e.what();
  }
  return "(parsed)";
}

TEST(ShapeFile, ParsesAllKeysCommentsAndBlankLines) {
  const Shape s = parse_shape_text(
      "morphcheck-shape 1\n"
      "# a comment\n"
      "\n"
      "name: tee\n"
      "  sequence:   B0L0  \n"
      "names: s b l\n"
      "source: first line\n"
      "source: second line\n",
      "tee.shape");
  EXPECT_EQ(s.name, "tee");
  EXPECT_EQ(s.tree.sequence(), "B0L0");
  EXPECT_EQ(s.tree.display_name(0), "s");
  EXPECT_EQ(s.tree.display_name(2), "l");
  EXPECT_EQ(s.source, "first line\nsecond line");
  EXPECT_EQ(s.origin, "tee.shape");
}

TEST(ShapeFile, NamesAreOptionalAndCrLfIsAccepted) {
  const Shape s = parse_shape_text("morphcheck-shape 1\r\nname: seed\r\nsequence:\r\n", "seed.shape");
  EXPECT_EQ(s.tree.size(), 1u);
  EXPECT_FALSE(s.tree.has_names());
  EXPECT_EQ(s.tree.display_name(0), "0");
}

TEST(ShapeFile, RoundTripsThroughFormat) {
  Shape s;
  s.name = "tee";
  s.tree = parse_sequence("B0L0");
  s.tree.set_names({"a", "b", "c"});
  s.source = "one\ntwo";
  const std::string text = format_shape_text(s);
  EXPECT_EQ(text, "morphcheck-shape 1\nname: tee\nsequence: B0L0\nnames: a b c\nsource: one\nsource: two\n");
  const Shape back = parse_shape_text(text, "x");
  EXPECT_EQ(back.name, s.name);
  EXPECT_TRUE(back.tree == s.tree);
  EXPECT_EQ(back.tree.display_name(1), "b");
  EXPECT_EQ(back.source, s.source);
}

TEST(ShapeFile, HeaderErrors) {
  EXPECT_EQ(error_of("name: x\n"), "bad.shape:1:1: error: expected 'morphcheck-shape 1' on the first line");
  EXPECT_EQ(error_of(""), "bad.shape:1:1: error: expected 'morphcheck-shape 1' on the first line");
  EXPECT_EQ(error_of("morphcheck-shape 2\nname: x\nsequence: B0\n"),
            "bad.shape:1:18: error: unsupported format version '2': this morphcheck reads version 1");
  EXPECT_EQ(error_of("morphcheck-shape\n"), "bad.shape:1:17: error: expected a space and the format version");
  EXPECT_EQ(error_of("morphcheck-shape 1 extra\n"), "bad.shape:1:20: error: unexpected text after the format version");
}

TEST(ShapeFile, KeyErrors) {
  EXPECT_EQ(error_of("morphcheck-shape 1\nname x\n"), "bad.shape:2:1: error: expected 'key: value', got no ':'");
  EXPECT_EQ(error_of("morphcheck-shape 1\ncolour: red\n"),
            "bad.shape:2:1: error: unknown key 'colour': expected name, sequence, names or source");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nname: b\n"),
            "bad.shape:3:1: error: duplicate key 'name' (first given on line 2)");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname : a\n"), "bad.shape:2:5: error: expected ':' right after the key");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\n"), "bad.shape:2:1: error: missing 'sequence:' line");
  EXPECT_EQ(error_of("morphcheck-shape 1\nsequence: B0\n"), "bad.shape:2:1: error: missing 'name:' line");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a b\nsequence: B0\n"),
            "bad.shape:2:8: error: a shape name may contain only letters, digits, '-', '_' and '.'");
}

TEST(ShapeFile, SequenceErrorsPointIntoTheLine) {
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: BBX0\n"),
            "bad.shape:3:13: error: in the sequence: unknown symbol 'X' at column 3: expected B, L, R or 0");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: BBBLB00RB000000\n"),
            "bad.shape:3:25: error: in the sequence: unbalanced '0' at column 15: no open branch to close");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: B\n"),
            "bad.shape:3:12: error: in the sequence: unbalanced sequence: 1 branch still open at the end "
            "(column 2); expected '0'");
}

TEST(ShapeFile, NameListErrors) {
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: B0\nnames: x\n"),
            "bad.shape:4:8: error: expected 2 node names (one per robot, in pre-order), got 1");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: B0L0\nnames: x y x\n"),
            "bad.shape:4:12: error: node name 'x' appears twice (first at column 8)");
  EXPECT_EQ(error_of("morphcheck-shape 1\nname: a\nsequence: B0\nnames: x y,z\n"),
            "bad.shape:4:11: error: a node name may contain only letters, digits, '-', '_' and '.'");
}

TEST(ShapeFile, ErrorCarriesItsPosition) {
  try {
    parse_shape_text("morphcheck-shape 1\nname: a\nsequence: BBX0\n", "dir/a.shape");
    FAIL();
  } catch (const ShapeFileError& e) {
    EXPECT_EQ(e.file(), "dir/a.shape");
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), 13u);
    EXPECT_EQ(e.message(), "in the sequence: unknown symbol 'X' at column 3: expected B, L, R or 0");
  }
}

TEST(ShapeFile, ReadsFromDiskAndReportsMissingFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "morphcheck_shape_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "tee.shape";
  std::ofstream(path) << "morphcheck-shape 1\nname: tee\nsequence: B0L0\n";
  EXPECT_EQ(read_shape_file(path).tree.sequence(), "B0L0");
  try {
    read_shape_file(dir / "missing.shape");
    FAIL();
  } catch (const ShapeFileError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(std::string(e.what()), (dir / "missing.shape").string() + ": error: cannot open the file");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace morphcheck::organisms
