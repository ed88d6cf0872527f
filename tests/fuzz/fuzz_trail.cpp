// libFuzzer harness: the Promela trail reader (promela/export.hpp,
// import_trail), on the output of `spin -t`. The first byte chooses the
// map (even: the tables export's, odd: the rules export's); the rest is
// the SPIN output. Either the trail reads as a path of the model or the
// reader throws ExportError with a message free of control bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "promela_instance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& p = morphcheck::fuzz::promela_instance();
  const std::string spin_output(reinterpret_cast<const char*>(data) + 1, size - 1);
  morphcheck::fuzz::read_trail((data[0] & 1) == 0 ? p.tables_map : p.rules_map, spin_output);
  return 0;
}
