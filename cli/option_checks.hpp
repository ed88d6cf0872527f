#pragma once
// CLI11 validators for option values that CLI11 itself would convert with
// wrap-around (unsigned "-1") or accept although they mean nothing ("nan"
// seconds, an empty file name, an empty item in a list). Each message names
// the option, since CLI11 prefixes it with the option's name.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace morphcheck::cli {

/// The value of decimal digits only (no sign, no space, no suffix), or
/// nullopt when `text` is anything else or does not fit in 64 bits.
std::optional<std::uint64_t> whole_number(std::string_view text);

/// Decimal digits only, within [min, max] (no sign, no wrap-around).
CLI::Validator unsigned_integer(std::uint64_t min, std::uint64_t max);
/// Decimal digits only (the range is the command's to check); `expected`
/// completes "'-1' is not a number: expected ...".
CLI::Validator digits_only(const std::string& expected);
/// A finite number of seconds in [min, max] (no nan, inf or sign games).
CLI::Validator seconds(double max, double min = 0);
/// Anything but the empty string.
CLI::Validator non_empty();
/// A comma-separated list without empty items (",,," means nothing).
CLI::Validator comma_list();
/// A size as parse_size reads it (size_option.hpp).
CLI::Validator size_value(const std::string& option);

}  // namespace morphcheck::cli
