#pragma once
// Sizes on the command line: a number with an optional K, M, G or T suffix
// (powers of 1024).

#include <cstddef>
#include <string_view>

namespace morphcheck::cli {

/// Throws InputError naming the option when the text is not a size.
std::size_t parse_size(std::string_view text, std::string_view option);

}  // namespace morphcheck::cli
