// `morphcheck merge A.json B.json ...`: joins the --json reports of the
// shards of one sweep into the report of the unsharded sweep (every shard
// exactly once, the same matrix), with the sweep's outputs and exit status.

#include <fmt/format.h>

#include <iostream>

#include "atomic_write.hpp"
#include "bounded_read.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "text_escape.hpp"
#include "morphcheck/reports/junit_report.hpp"
#include "morphcheck/reports/sweep_report.hpp"

namespace morphcheck::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> files;
  bool text = false;
  std::string junit_file;
  std::string markdown_file;
};

int run_merge(const MergeOptions& o) {
  std::vector<NamedPath> inputs;
  for (const auto& f : o.files) inputs.push_back({"FILE", f});
  refuse_overlapping_paths(inputs, {{"--junit", o.junit_file}, {"--markdown", o.markdown_file}});
  std::vector<reports::SweepReport> shards;
  for (const auto& f : o.files) {
    const std::string text = read_input_file(f, "sweep report");
    try {
      shards.push_back(reports::sweep_from_json(text, f));
    } catch (const reports::SweepFormatError& e) {
      throw InputError(e.what());
    }
  }
  reports::SweepReport merged;
  try {
    merged = reports::merge_sweeps(shards);
  } catch (const reports::SweepFormatError& e) {
    throw InputError(e.what());
  }
  // The text repeats reasons and paths read from the shards: escaped for the terminal.
  std::cout << (o.text ? escape_text(reports::sweep_to_text(merged), true) : reports::sweep_to_json(merged));
  if (!o.junit_file.empty()) write_file_atomically(o.junit_file, reports::sweep_to_junit(merged));
  if (!o.markdown_file.empty()) write_file_atomically(o.markdown_file, reports::sweep_to_markdown(merged));
  return reports::exit_code_for(merged);
}

}  // namespace

void register_merge_command(CLI::App& app) {
  auto opts = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the --json reports of a sharded sweep into one");
  cmd->footer("Exit status as for sweep: 0, 1 violated, 3 incomplete, 2 bad input (shards missing or mixed).");
  cmd->add_option("files", opts->files, "The shards' morphcheck-sweep JSON files")->required();
  cmd->add_flag("--text", opts->text, "Print the summary table instead of the merged JSON");
  cmd->add_option("--junit", opts->junit_file, "Write JUnit XML of the merged sweep")->check(non_empty());
  cmd->add_option("--markdown", opts->markdown_file, "Write a markdown summary of the merged sweep")->check(non_empty());
  cmd->callback([opts] { set_exit_code(run_merge(*opts)); });
}

namespace {
const CommandRegistration registration{46, register_merge_command};
}

}  // namespace morphcheck::cli
