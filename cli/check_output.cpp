#include "check_output.hpp"

#include <fmt/format.h>

#include <iostream>
#include <stdexcept>

#include "atomic_write.hpp"
#include "commands.hpp"

namespace morphcheck::cli {

void print_json_documents(const std::vector<std::string>& docs) {
  if (docs.size() == 1) {
    std::cout << docs.front();
    return;
  }
  std::cout << "[\n";
  for (std::size_t i = 0; i < docs.size(); ++i) std::cout << docs[i] << (i + 1 < docs.size() ? ",\n" : "");
  std::cout << "]\n";
}

int write_trace_file(const std::optional<std::string>& trace_json, const std::string& file, const std::string& property,
                     bool json, int code) {
  if (!trace_json) return code;
  std::cout.flush();
  try {
    write_file_atomically(file, *trace_json);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", e.what());
    return kExitBadInput;
  }
  if (!json && file != "-") fmt::print("  counterexample to {} written to {}\n", property, file);
  return code;
}

}  // namespace morphcheck::cli
