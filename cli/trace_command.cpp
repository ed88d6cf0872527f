// `morphcheck trace FILE`: prints a counterexample file as steps a person
// can follow, with the organism drawn whenever it changes.
//
// Checking the trace against the model (every step a transition of the
// instance the trace names) is pending (issue 10, item 5); until then the
// file is only checked for its format, and --no-verify is accepted so that
// scripts can already ask for printing without that check.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "bounded_read.hpp"
#include "commands.hpp"
#include "morphcheck/reports/trace.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

struct TraceOptions {
  std::string file;
  bool no_verify = false;
};

int run_trace(const TraceOptions& o) {
  const std::string text = read_input_file(o.file, "trace file");
  try {
    std::cout << reports::trace_to_text(reports::trace_from_json(text, o.file));
  } catch (const reports::TraceFormatError& e) {
    fmt::print(stderr, "{}\n", escape_text(e.what(), true));
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

void register_trace_command(CLI::App& app) {
  auto options = std::make_shared<TraceOptions>();
  CLI::App* cmd = app.add_subcommand("trace", "Print a counterexample trace (JSON) as text");
  cmd->add_option("file", options->file, "A trace written by `morphcheck check --trace`")->required();
  cmd->add_flag("--no-verify", options->no_verify,
                "Print without checking the steps against the model (that check is not implemented yet)");
  cmd->callback([options] { set_exit_code(run_trace(*options)); });
}

namespace {
const CommandRegistration registration{40, register_trace_command};
}

}  // namespace morphcheck::cli
