#pragma once
// Scratch files for the command-line tests: one directory per test process,
// removed at exit, so that tests can plant files, FIFOs and symlinks.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace morphcheck::testing {

inline std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("morphcheck_h10_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path scratch(const std::string& name) { return scratch_dir() / name; }

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace morphcheck::testing
