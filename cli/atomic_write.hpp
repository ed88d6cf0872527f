#pragma once
// Writing an output file so that it is either complete or absent: the text
// goes to a temporary file beside the target, which is then renamed over it.

#include <filesystem>
#include <string_view>

namespace morphcheck::cli {

/// Throws std::runtime_error (with the path and the reason) when the file
/// cannot be written; the temporary file is removed then.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace morphcheck::cli
