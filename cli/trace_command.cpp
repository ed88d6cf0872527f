// `morphcheck trace FILE`: prints a counterexample file as steps a person
// can follow, with the organism drawn whenever it changes.

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::cli {

namespace {

int run_trace(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open trace file '{}'", file));
  std::ostringstream text;
  text << in.rdbuf();
  try {
    std::cout << reports::trace_to_text(reports::trace_from_json(text.str(), file));
  } catch (const reports::TraceFormatError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

void register_trace_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("trace", "Print a counterexample trace (JSON) as text");
  cmd->add_option("file", *file, "A trace written by `morphcheck check --trace`")->required();
  cmd->callback([file] { set_exit_code(run_trace(*file)); });
}

namespace {
const CommandRegistration registration{40, register_trace_command};
}

}  // namespace morphcheck::cli
