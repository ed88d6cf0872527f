#pragma once
// The end of a `check` run, shared by the explicit engines (check_command.cpp,
// any_k_check.cpp): the JSON documents, one or an array of them, and the
// counterexample file, written after every report so that a file that
// cannot be written never costs the verdicts.

#include <optional>
#include <string>
#include <vector>

namespace morphcheck::cli {

/// Prints `docs` to stdout: the document alone, or a JSON array of them.
void print_json_documents(const std::vector<std::string>& docs);

/// Writes the trace (if any) to `file` ("-" is stdout) and says so unless
/// `json`; returns `code`, or the bad-input code when the file cannot be written.
int write_trace_file(const std::optional<std::string>& trace_json, const std::string& file, const std::string& property,
                     bool json, int code);

}  // namespace morphcheck::cli
