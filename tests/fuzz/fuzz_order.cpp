// libFuzzer harness: the order file reader (organisms/assembly_order.hpp,
// parse_order_file), for a few shapes. Any input either reads as an order
// of the shape that writes back and reads again the same, or raises
// OrderFileError with a message free of control bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "morphcheck/organisms/assembly_order.hpp"
#include "morphcheck/organisms/resolve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::organisms;
  static const std::vector<Tree> trees = [] {
    std::vector<Tree> t;
    for (const char* name : {"B0", "H", "organism1", "organism2"}) t.push_back(resolve_shape(name).tree);
    return t;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const Tree& tree : trees) {
    try {
      const AssemblyOrder order = parse_order_file(text, "fuzz.order", tree);
      if (parse_order_file(order_file_text(tree, order), "again.order", tree) != order) __builtin_trap();
    } catch (const OrderFileError& e) {
      for (const char c : std::string(e.what())) {
        if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();
      }
    }
  }
  return 0;
}
