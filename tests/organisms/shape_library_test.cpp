// The shapes that ship in the library, and how a SHAPE argument resolves.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "morphcheck/organisms/shape_file.hpp"
#include "morphcheck/organisms/shape_library.hpp"

namespace morphcheck::organisms {
namespace {

TEST(ShapeLibrary, HoldsTheShapesTheIssueAsksFor) {
  const std::vector<std::string> names = library_names();
  for (const char* required : {"organism1", "organism2", "cross", "snake", "H", "crossing7", "snake5", "z8"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(ShapeLibrary, EveryShapeParsesIsNamedAfterItsFileSaysWhereItComesFromAndIsOpen) {
  for (const std::string& name : library_names()) {
    const std::optional<Shape> shape = library_shape(name);
    ASSERT_TRUE(shape.has_value()) << name;
    EXPECT_EQ(shape->name, name);
    EXPECT_EQ(shape->origin, "library");
    EXPECT_FALSE(shape->source.empty()) << name << " must say where it comes from";
    const ShapeAnalysis a = analyse_shape(shape->tree);
    EXPECT_TRUE(a.embeddable) << name;
    EXPECT_TRUE(a.single_entry_open) << name;
    EXPECT_EQ(a.some_order_open, true) << name;
    // No library name may read as a sequence, or the resolver could not
    // tell them apart.
    EXPECT_THROW(parse_sequence(name), ParseError) << name;
  }
}

TEST(ShapeLibrary, SizesOfTheExperimentShapes) {
  EXPECT_EQ(library_shape("crossing7")->tree.size(), 7u);
  EXPECT_EQ(library_shape("snake5")->tree.size(), 5u);
  EXPECT_EQ(library_shape("z8")->tree.size(), 8u);
  EXPECT_EQ(library_shape("H")->tree.size(), 7u);
  EXPECT_EQ(library_shape("cross")->tree.sequence(), "B0L0R0");
}

TEST(ShapeLibrary, UnknownNameAndText) {
  EXPECT_FALSE(library_shape("nosuch").has_value());
  EXPECT_TRUE(library_text("organism2")->starts_with("morphcheck-shape 1\n"));
}

TEST(Resolve, LibraryNameThenFileThenSequence) {
  EXPECT_EQ(resolve_shape("organism2").origin, "library");
  const Shape seq = resolve_shape("BB00");
  EXPECT_EQ(seq.origin, "sequence");
  EXPECT_EQ(seq.name, "BB00");
  EXPECT_EQ(resolve_shape("").tree.size(), 1u);

  const auto dir = std::filesystem::temp_directory_path() / "morphcheck_resolve_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "tee.shape";
  std::ofstream(path) << "morphcheck-shape 1\nname: tee\nsequence: B0L0\n";
  const Shape file = resolve_shape(path.string());
  EXPECT_EQ(file.origin, path.string());
  EXPECT_EQ(file.tree.sequence(), "B0L0");
  std::filesystem::remove_all(dir);
}

TEST(Resolve, ErrorsSayWhatWentWrong) {
  try {
    resolve_shape("organism3");
    FAIL();
  } catch (const ShapeNotFound& e) {
    EXPECT_TRUE(std::string(e.what()).starts_with("unknown shape 'organism3': not a library shape (H, cross,"))
        << e.what();
  }
  EXPECT_THROW(resolve_shape("BBX0"), ParseError);
  EXPECT_THROW(resolve_shape("missing.shape"), ShapeFileError);
  EXPECT_THROW(resolve_shape("./nosuch"), ShapeFileError);
}

}  // namespace
}  // namespace morphcheck::organisms
