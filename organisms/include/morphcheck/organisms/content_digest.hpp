#pragma once
// A file's identity by content: the SHA-256 of its bytes, as 64 lowercase
// hex digits. A trace records the digest of the shape file it was made
// from, so that `trace` can tell that file from one edited since.

#include <string>
#include <string_view>

namespace morphcheck::organisms {

std::string sha256_hex(std::string_view bytes);

/// 64 lowercase hex digits: what sha256_hex writes.
bool is_sha256_hex(std::string_view text);

}  // namespace morphcheck::organisms
