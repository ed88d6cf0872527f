#pragma once
// Reading an input file whole, but only a regular file and only up to a
// size: /dev/zero or a FIFO would never end, and a directory is no file.

#include <cstddef>
#include <string>

namespace morphcheck::cli {

/// Far beyond any trace or shape morphcheck writes (a few hundred KiB).
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

/// The file's bytes. Throws InputError ("cannot read <what> 'FILE': why")
/// when it cannot be opened, is not a regular file or is larger than
/// max_bytes.
std::string read_input_file(const std::string& path, const char* what, std::size_t max_bytes = kMaxInputBytes);

}  // namespace morphcheck::cli
