#include "spin_runner.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace morphcheck::testing {

int run_shell(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) output.append(buf.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string spin_missing() {
  std::string out;
  if (run_shell("command -v spin", out) != 0) return "spin is not installed (Debian package spin; scripts/setup.sh)";
  if (run_shell("command -v cc", out) != 0) return "no C compiler (cc) to build SPIN's pan";
  return "";
}

SpinResult run_spin(const std::string& promela, const std::string& pan_options) {
  SpinResult r;
  std::string templ = (std::filesystem::temp_directory_path() / "morphcheck-spin-XXXXXX").string();
  if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
  r.dir = templ;
  std::ofstream(r.dir / "model.pml") << promela;
  std::string out;
  const std::string cd = "cd '" + r.dir.string() + "' && ";
  if (run_shell(cd + "spin -a model.pml", out) != 0) throw std::runtime_error("spin -a failed:\n" + out);
  if (run_shell(cd + "cc -O0 -w -DSAFETY -DNOCLAIM -o pan pan.c", out) != 0) throw std::runtime_error("cc pan.c failed:\n" + out);
  run_shell(cd + "./pan -m1000000 -w20 -n " + (pan_options.empty() ? std::string("-c0") : pan_options), r.report);
  std::smatch m;
  if (std::regex_search(r.report, m, std::regex(R"((\d+) states, stored)"))) r.stored = std::stoull(m[1]);
  else throw std::runtime_error("pan reported no state count:\n" + r.report);
  if (std::regex_search(r.report, m, std::regex(R"((\d+) transitions \(= stored\+matched\))"))) r.transitions = std::stoull(m[1]);
  if (std::regex_search(r.report, m, std::regex(R"(errors: (\d+))"))) r.errors = std::stoi(m[1]);
  const std::regex assertion(R"(assertion violated (\w+))");
  for (auto it = std::sregex_iterator(r.report.begin(), r.report.end(), assertion); it != std::sregex_iterator(); ++it) {
    std::string name = (*it)[1];
    for (char& c : name) if (c == '_') c = '-';
    r.violated.insert(name);
  }
  if (std::regex_search(r.report, std::regex(R"(pan:\d+: invalid end state)"))) r.violated.insert("no-deadlock");
  return r;
}

}  // namespace morphcheck::testing
