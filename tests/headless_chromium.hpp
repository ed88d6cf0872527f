#pragma once
// Debian's chromium, headless, for the tests of pages and pictures: where
// it is, and a command's standard output. A test that needs it skips
// (GTEST_SKIP) when it is not installed; scripts/setup.sh installs it.
#include <cstdio>
#include <filesystem>
#include <string>

namespace morphcheck::testing {

inline std::string find_chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return "";
}

/// Runs a command, returns its standard output.
inline std::string run_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

/// The command line that runs chromium headless with a profile of its own
/// in `dir` (a test's temporary folder), at most 120 s, then `what`
/// (e.g. "--dump-dom file:///..."); its stderr is dropped.
inline std::string chromium_command(const std::string& chromium, const std::filesystem::path& dir, const std::string& what) {
  return "timeout 120 " + chromium + " --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars "
         "--user-data-dir=" + (dir / "profile").string() + " " + what + " 2>/dev/null";
}

}  // namespace morphcheck::testing
