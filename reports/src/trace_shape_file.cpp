#include "morphcheck/reports/trace_shape_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <vector>

#include "morphcheck/organisms/shape_file.hpp"
#include "morphcheck/organisms/shape_library.hpp"
#include "morphcheck/organisms/text_escape.hpp"

namespace morphcheck::reports {

namespace {

std::string quoted(const std::string& text) { return "\"" + organisms::escape_text(text) + "\""; }

std::string short_digest(const std::string& sha256) { return sha256.substr(0, 12); }

/// Whether a trace names its shape in a way verify_trace checks by itself.
bool named_by_library_or_sequence(const TraceConfig& c) {
  if (organisms::library_shape(c.shape)) return true;
  try {
    organisms::parse_sequence(c.shape, organisms::kMaxRobots);
    return true;
  } catch (const organisms::ParseError&) {
    return false;
  }
}

}  // namespace

void record_shape_file(Trace& trace, const organisms::Shape& shape) {
  if (shape.digest.empty()) return;  // read from no file
  trace.config.shape_file = TraceShapeFile{shape.origin, shape.digest};
}

ShapeFileLookup find_shape_file(const Trace& trace, const std::string& trace_path, const std::string& given) {
  const std::optional<TraceShapeFile>& recorded = trace.config.shape_file;
  ShapeFileLookup out;
  if (!recorded && given.empty()) {
    if (!named_by_library_or_sequence(trace.config)) {
      out.note = fmt::format("robot names: not verified: the trace does not record the shape file {} was read from "
                             "(give it with --shape-file)", quoted(trace.config.shape));
    }
    return out;
  }
  std::vector<std::filesystem::path> candidates;
  if (!given.empty()) {
    candidates.emplace_back(given);
  } else {
    const std::filesystem::path path(recorded->path);
    candidates.push_back(path);
    if (path.is_relative()) {
      const std::filesystem::path beside = (std::filesystem::path(trace_path).parent_path() / path).lexically_normal();
      if (beside.lexically_normal() != path.lexically_normal()) candidates.push_back(beside);
    }
  }
  std::string problem;  // of the last candidate tried
  for (const std::filesystem::path& p : candidates) {
    try {
      organisms::Shape shape = organisms::read_shape_file(p);
      if (recorded && shape.digest != recorded->sha256) {
        problem = fmt::format("{} has changed since the trace was written (sha256 {}, the trace records {})",
                              quoted(p.string()), short_digest(shape.digest), short_digest(recorded->sha256));
        continue;
      }
      out.note = recorded ? fmt::format("robot names: verified against {} (sha256 {})", quoted(p.string()), short_digest(shape.digest))
                          : fmt::format("robot names: verified against {} (given; the trace records no shape file)",
                                        quoted(p.string()));
      out.shape = std::move(shape);
      return out;
    } catch (const std::exception& e) {  // ShapeFileError, ParseError: no file to verify against
      if (problem.empty()) problem = organisms::escape_text(e.what());
    }
  }
  out.note = fmt::format("robot names: not verified: {}", problem);
  return out;
}

}  // namespace morphcheck::reports
