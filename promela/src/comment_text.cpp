#include "comment_text.hpp"

#include <fmt/format.h>

namespace morphcheck::promela::detail {

std::string comment_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool printable = c >= 0x20 && c <= 0x7e;
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    const char prev = i > 0 ? text[i - 1] : '\0';
    // Escaping both halves of "*/" and "/*" keeps either from forming with
    // a neighbour in the generated text, whatever stands around the line.
    const bool dangerous = c == '\\' || (c == '*' && (next == '/' || prev == '/')) || (c == '/' && (prev == '*' || next == '*')) ||
                           (c == '?' && (next == '?' || prev == '?'));
    if (printable && !dangerous) {
      out += c;
    } else {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    }
  }
  return out;
}

}  // namespace morphcheck::promela::detail
