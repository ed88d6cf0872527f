#pragma once
// Writing an output file so that it is either complete or absent: the text
// goes to a temporary file created exclusively beside the target, which is
// then renamed over it. A target that exists and is not a regular file (a
// FIFO, /dev/null, a terminal) is written directly, since renaming over it
// would replace the device with a file; "-" means standard output, and so
// does a path that names the file standard output (or error) is open on.

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace morphcheck::cli {

/// An output that cannot be written: exit 2 (commands.hpp), never 1, which means "violated".
class OutputError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws OutputError ("cannot write PATH: reason") when the file
/// cannot be written; the temporary file is removed then.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace morphcheck::cli
