#include "option_checks.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "commands.hpp"
#include "size_option.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

bool digits_only_text(std::string_view text) {
  bool digits = !text.empty();
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  return digits;
}

}  // namespace

std::optional<std::uint64_t> whole_number(std::string_view text) {
  if (!digits_only_text(text)) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

CLI::Validator unsigned_integer(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        const std::string expected = fmt::format("expected a whole number from {} to {}", min, max);
        if (!digits_only_text(text)) return fmt::format("'{}' is not a number: {}", escape_text(text), expected);
        const auto value = whole_number(text);
        if (!value || *value < min || *value > max) {
          return fmt::format("'{}' is out of range: {}", escape_text(text), expected);
        }
        return {};
      },
      fmt::format("UINT in [{} - {}]", min, max));
}

CLI::Validator digits_only(const std::string& expected) {
  return CLI::Validator(
      [expected](std::string& text) -> std::string {
        return digits_only_text(text) ? std::string{} : fmt::format("'{}' is not a number: expected {}", escape_text(text), expected);
      },
      "UINT");
}

CLI::Validator seconds(double max, double min) {
  return CLI::Validator(
      [max, min](std::string& text) -> std::string {
        const std::string expected = fmt::format("expected a number of seconds from {:.0f} to {:.0f}", min, max);
        double value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        // from_chars reads "nan" and "inf"; neither is a limit.
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value) ||
            value < min || value > max) {
          return fmt::format("'{}' is not a time limit: {}", escape_text(text), expected);
        }
        return {};
      },
      "SECONDS");
}

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return text.empty() ? "expected a value, got an empty string" : ""; },
      "TEXT");
}

CLI::Validator comma_list() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t start = 0;
        for (;;) {
          const std::size_t comma = text.find(',', start);
          const std::size_t end = comma == std::string::npos ? text.size() : comma;
          if (end == start) return fmt::format("'{}' has an empty item: expected words separated by single commas",
                                               escape_text(text));
          if (comma == std::string::npos) return {};
          start = comma + 1;
        }
      },
      "LIST");
}

CLI::Validator size_value(const std::string& option) {
  return CLI::Validator(
      [option](std::string& text) -> std::string {
        try {
          parse_size(text, option);
        } catch (const InputError& e) {
          // CLI11 puts the option's name in front already.
          const std::string what = e.what();
          return what.substr(option.size() + 2);
        }
        return {};
      },
      "SIZE");
}

}  // namespace morphcheck::cli
