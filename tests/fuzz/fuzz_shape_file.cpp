// libFuzzer harness: the shape file reader (organisms/shape_file.hpp). Any
// input either reads as a shape that writes back and reads again to the
// same sequence, or raises ShapeFileError with a message free of control
// bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "morphcheck/organisms/shape_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::organisms;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Shape shape = parse_shape_text(text, "fuzz.shape");
    const Shape again = parse_shape_text(format_shape_text(shape), "again.shape");
    if (again.tree.sequence() != shape.tree.sequence() || again.name != shape.name) __builtin_trap();
  } catch (const ShapeFileError& e) {
    for (const char c : std::string(e.what())) {
      if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();  // escaped: nothing raw reaches a terminal
    }
  }
  return 0;
}
