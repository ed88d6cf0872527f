// `morphcheck trace FILE`: checks that a counterexample file is a run of the
// model it names (reports/trace_verify.hpp), then prints it as steps a
// person can follow, with the organism drawn whenever it changes. A file
// that is not such a run is refused (exit 2) before anything is printed, so
// that what is printed is evidence; --no-verify prints any well-formed file.
//
// A trace made from a shape file records the file's path and digest; when
// the file is found unchanged the robot names must be its own, and when it
// is not, a last line says that the names are not verified.
//
// Exit codes: 0 printed (verified, or --no-verify); 2 bad input (the format,
// or a step that is not a transition, or an end that violates nothing, or
// robot names that are not those of the shape file);
// 3 printed, but a limit stopped the check of the end (unverified).
// --svg FILE also draws the trace as a message sequence chart
// (reports/trace_chart.hpp), written atomically once the trace is accepted:
// a refused trace leaves no picture.

#include <fmt/format.h>

#include <cstdint>
#include <iostream>
#include <memory>

#include "atomic_write.hpp"
#include "bounded_read.hpp"
#include "commands.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_chart.hpp"
#include "morphcheck/reports/trace_shape_file.hpp"
#include "morphcheck/reports/trace_verify.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

constexpr int kExitUnverified = 3;  // as `check` stopped at a limit: nothing claimed

struct TraceOptions {
  std::string file;
  std::string shape_file;
  bool no_verify = false;
  std::string svg;
  std::uint64_t verify_max_states = reports::TraceVerifyLimits{}.max_states;
};

int run_trace(const TraceOptions& o) {
  refuse_overlapping_paths({{"FILE", o.file}}, {{"--svg", o.svg}});
  const std::string text = read_input_file(o.file, "trace file");
  try {
    const reports::Trace trace = reports::trace_from_json(text, o.file);
    if (o.no_verify) {
      if (!o.svg.empty()) write_file_atomically(o.svg, reports::trace_to_svg(trace));
      std::cout << reports::trace_to_text(trace);
      return kExitSuccess;
    }
    reports::TraceVerifyLimits limits;
    limits.max_states = o.verify_max_states;
    // A trace made from a shape file: its robot names are the file's, if the file is there (trace_shape_file.hpp).
    const reports::ShapeFileLookup names = reports::find_shape_file(trace, o.file, o.shape_file);
    const reports::TraceVerification v = reports::verify_trace(trace, o.file, limits, names.shape ? &*names.shape : nullptr);
    if (!o.svg.empty()) write_file_atomically(o.svg, reports::trace_to_svg(trace));
    std::cout << reports::trace_to_text(trace) << v.summary << "\n";
    if (!names.note.empty()) std::cout << names.note << "\n";
    return v.complete ? kExitSuccess : kExitUnverified;
  } catch (const reports::TraceFormatError& e) {
    fmt::print(stderr, "{}\n", escape_text(e.what(), true));
    return kExitBadInput;
  }
}

}  // namespace

void register_trace_command(CLI::App& app) {
  auto options = std::make_shared<TraceOptions>();
  CLI::App* cmd = app.add_subcommand("trace", "Check a counterexample trace (JSON) against its model and print it as text");
  cmd->add_option("file", options->file, "A trace written by `morphcheck check --trace`")->required();
  cmd->add_flag("--no-verify", options->no_verify,
                "Print without checking that the steps are a run of the model ending in a violation");
  cmd->add_option("--shape-file", options->shape_file,
                  "The shape file the trace was made from, when it is no longer where the trace says (its robot names "
                  "are verified against it)");
  cmd->add_option("--svg", options->svg,
                  "Also draw the trace as a message sequence chart (SVG): lifelines per robot and face, messages, "
                  "losses, faults, state changes, the violation and a lasso's cycle")
      ->check(non_empty());
  cmd->add_option("--verify-max-states", options->verify_max_states,
                  "always-assemblable: states explored from the last state to show the shape unreachable; "
                  "beyond it the trace is printed as unverified (exit 3)")
      ->check(unsigned_integer(1, UINT64_MAX))
      ->capture_default_str();
  cmd->callback([options] { set_exit_code(run_trace(*options)); });
}

namespace {
const CommandRegistration registration{40, register_trace_command};
}

}  // namespace morphcheck::cli
