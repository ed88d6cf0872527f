#include "size_option.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <limits>

#include "commands.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

std::size_t parse_size(std::string_view text, std::string_view option) {
  const auto bad = [&](std::string_view why) {
    return InputError(fmt::format("{}: '{}' is not a size: {}", option, escape_text(text), why));
  };
  constexpr std::string_view kExpected = "expected a positive number with an optional K, M, G or T suffix, e.g. 512M";
  // from_chars would accept a leading '-' for a signed type only; digits
  // first keeps "-1" and "+1" out.
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front()))) throw bad(kExpected);
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) throw bad("too large");
  std::string_view rest(end, static_cast<std::size_t>(text.data() + text.size() - end));
  std::size_t scale = 1;
  if (rest.size() == 1 || (rest.size() == 2 && (rest[1] == 'B' || rest[1] == 'b'))) {
    switch (std::toupper(static_cast<unsigned char>(rest[0]))) {
      case 'K': scale = std::size_t{1} << 10; break;
      case 'M': scale = std::size_t{1} << 20; break;
      case 'G': scale = std::size_t{1} << 30; break;
      case 'T': scale = std::size_t{1} << 40; break;
      default: scale = 0;
    }
  } else if (!rest.empty()) {
    scale = 0;
  }
  if (ec != std::errc{} || scale == 0 || value == 0) throw bad(kExpected);
  // 16777216T is 2^64 bytes: it must not wrap to 0 ("no limit").
  if (value > std::numeric_limits<std::size_t>::max() / scale) throw bad("too large");
  return value * scale;
}

}  // namespace morphcheck::cli
