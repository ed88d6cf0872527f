#pragma once
// Text from users and files reaches the terminal only escaped: a NUL, ESC or
// CR byte (or a byte that is not UTF-8) could cut a message short, move the
// cursor or rewrite what was printed before. Such bytes become \xNN.

#include <string>
#include <string_view>

namespace morphcheck::cli {

/// Control bytes (C0, DEL, C1) and bytes that are not valid UTF-8 as \xNN;
/// with keep_newlines, '\n' and '\t' stay (for multi-line messages).
std::string escape_text(std::string_view text, bool keep_newlines = false);

}  // namespace morphcheck::cli
