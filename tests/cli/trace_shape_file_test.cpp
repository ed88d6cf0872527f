// A trace made from a shape file (issue 27, item 3): it records the file's
// path and SHA-256, and `trace` verifies the robot names against the file
// when it finds it unchanged (where the trace says, beside the trace, or
// given with --shape-file), and says plainly when it cannot.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "run_command.hpp"
#include "test_files.hpp"

namespace morphcheck::testing {
namespace {

using nlohmann::json;

// B0 named as the file names it; a lost MSG-DockingReady deadlocks it.
const std::string kShape = "morphcheck-shape 1\nname: myshape\nsequence: B0\nnames: seed arm\n";

/// Writes the shape file into `dir`, checks it and returns the trace written beside it.
std::filesystem::path traced(const std::filesystem::path& dir, const std::string& shape_text = kShape) {
  std::filesystem::create_directories(dir);
  write_text(dir / "my.shape", shape_text);
  const auto trace = dir / "t.json";
  const CommandResult r = run_morphcheck({"check", (dir / "my.shape").string(), "--faults", "ir-loss:docking-ready",
                                          "--docking-give-up", "off", "-q", "--property", "no-deadlock", "--trace",
                                          trace.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  return trace;
}

TEST(TraceShapeFile, TheTraceRecordsTheFileAndItsNamesAreVerifiedAgainstIt) {
  const auto dir = scratch("shape_file_ok");
  const auto trace = traced(dir);
  const json doc = json::parse(read_text(trace));
  EXPECT_EQ(doc["configuration"]["shape_file"]["path"], (dir / "my.shape").string());
  // sha256sum of kShape.
  EXPECT_EQ(doc["configuration"]["shape_file"]["sha256"], "eaf3af81789a524c5e87376aed5e2322a8713ea09dfee733fb7515b938ad6232");
  EXPECT_EQ(doc["configuration"]["node_names"], json::array({"seed", "arm"}));
  const CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nverified: 6 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nrobot names: verified against \"" + (dir / "my.shape").string() + "\" (sha256 eaf3af81789a)\n"),
            std::string::npos)
      << r.out;
}

TEST(TraceShapeFile, ANameThatIsNotTheFilesIsRefused) {
  const auto trace = traced(scratch("shape_file_renamed"));
  json doc = json::parse(read_text(trace));
  doc["configuration"]["node_names"][1] = "ARM";
  write_text(trace, doc.dump());
  const CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("/configuration/node_names/1: robot 1 of the shape file \""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is named \"arm\", the trace has \"ARM\""), std::string::npos) << r.err;
}

TEST(TraceShapeFile, AChangedOrMissingFileLeavesTheNamesUnverifiedAndSaysSo) {
  const auto dir = scratch("shape_file_changed");
  const auto trace = traced(dir);
  write_text(dir / "my.shape", "morphcheck-shape 1\nname: myshape\nsequence: B0\nnames: seed other\n");
  CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: not verified: \"" + (dir / "my.shape").string() +
                       "\" has changed since the trace was written (sha256 "),
            std::string::npos)
      << r.out;
  std::filesystem::remove(dir / "my.shape");
  r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: not verified: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot open the file"), std::string::npos) << r.out;
  // Given with --shape-file, the file must still be the one the trace records.
  write_text(scratch("elsewhere.shape"), kShape);
  r = run_morphcheck({"trace", trace.string(), "--shape-file", scratch("elsewhere.shape").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: verified against \"" + scratch("elsewhere.shape").string() + "\""), std::string::npos)
      << r.out;
}

TEST(TraceShapeFile, ARelativePathIsLookedForBesideTheTrace) {
  const auto dir = scratch("shape_file_moved");
  const auto trace = traced(dir);
  json doc = json::parse(read_text(trace));
  doc["configuration"]["shape_file"]["path"] = "my.shape";  // as `check my.shape` run in dir writes it
  write_text(trace, doc.dump());
  const CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: verified against \"" + (dir / "my.shape").string() + "\""), std::string::npos) << r.out;
}

// A shape file may call itself by a library name: its names are the file's,
// not the library shape's (before the record, such a trace was refused).
TEST(TraceShapeFile, AFileNamedLikeALibraryShapeIsCheckedAgainstTheFile) {
  const auto trace = traced(scratch("shape_file_b0"), "morphcheck-shape 1\nname: B0\nsequence: B0\nnames: seed arm\n");
  const CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: verified against "), std::string::npos) << r.out;
}

TEST(TraceShapeFile, ATraceThatRecordsNoFileSaysTheNamesAreUnverified) {
  const auto trace = traced(scratch("shape_file_old"));
  json doc = json::parse(read_text(trace));
  doc["configuration"].erase("shape_file");  // as traces were written before the record
  write_text(trace, doc.dump());
  const CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrobot names: not verified: the trace does not record the shape file \"myshape\" was read from"),
            std::string::npos)
      << r.out;
}

TEST(TraceShapeFile, TheRecordIsReadStrictly) {
  const auto trace = traced(scratch("shape_file_bad"));
  const json good = json::parse(read_text(trace));
  json doc = good;
  doc["configuration"]["shape_file"]["sha256"] = "ABC";
  write_text(trace, doc.dump());
  CommandResult r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/configuration/shape_file/sha256: expected 64 lowercase hex digits (SHA-256), got \"ABC\""),
            std::string::npos)
      << r.err;
  doc = good;
  doc["configuration"]["shape_file"] = "my.shape";
  write_text(trace, doc.dump());
  r = run_morphcheck({"trace", trace.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/configuration/shape_file: expected an object"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace morphcheck::testing
