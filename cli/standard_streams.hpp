#pragma once
// Standard output is where reports go, so a failure to write it is an
// error like any other output file's (exit 2 with a message), not a
// success with nothing written: `> /dev/full`, a closed stdout (`>&-`), a
// full disk behind a redirection.

#include <string>

namespace morphcheck::cli {

/// At start-up: a closed descriptor 0, 1 or 2 is opened on /dev/null, read
/// only, so that no file the command opens later takes its number (a trace
/// would receive the report) and a write to a closed stdout still fails.
void reserve_standard_descriptors();

/// At exit: flushes stdout; empty when everything printed was written, else why not.
std::string standard_output_error();

}  // namespace morphcheck::cli
