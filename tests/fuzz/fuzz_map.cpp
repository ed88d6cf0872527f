// libFuzzer harness: the Promela side map (promela/export.hpp,
// import_trail), read with a SPIN output that walks the instance's
// six-step deadlock. Any map either reads (and the trail with it) or the
// reader throws ExportError with a message free of control bytes: a map
// of the wrong shape (an entry that is no object, a key that is no list
// of numbers) must not escape as a JSON library exception.

#include <cstddef>
#include <cstdint>
#include <string>

#include "promela_instance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The trails SPIN prints for the deadlock with each map (their ids
  // differ); the rules one for a map that says it is a rules map.
  static const std::string kTables = "      MC 0\n      MC 1\n      MC 2\n      MC 3\n      MC 8\n      MC 15\n";
  static const std::string kRules = "      MC 41\n      MC 0\n      MC 5\n      MC 9\n      MC 17\n      MC 24\n";
  const std::string map(reinterpret_cast<const char*>(data), size);
  morphcheck::fuzz::read_trail(map, map.find("rules-map") != std::string::npos ? kRules : kTables);
  return 0;
}
