// libFuzzer harness: the symbol-sequence parser (organisms/sequence.hpp).
// Any input either parses to a tree whose canonical sequence parses back to
// the same text, or raises ParseError; nothing else (no crash, no other
// exception, no sanitizer report).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "morphcheck/organisms/sequence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::organisms;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Tree tree = parse_sequence(text, kMaxRobots);
    const std::string again = tree.sequence();
    if (parse_sequence(again, kMaxRobots).sequence() != again) __builtin_trap();
  } catch (const ParseError&) {
  }
  return 0;
}
