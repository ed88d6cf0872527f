#pragma once
// Text from users and files reaches the terminal only escaped: a NUL, ESC or
// CR byte (or a byte that is not UTF-8) could cut a message short, move the
// cursor or rewrite what was printed before. Such bytes become \xNN. Every
// library that prints what it read uses these (shape files here, traces in
// reports/, messages in cli/).

#include <cstddef>
#include <string>
#include <string_view>

namespace morphcheck::organisms {

/// Length of the valid UTF-8 sequence at text[i] (1 for ASCII), or 0 for a
/// byte that starts none (overlong forms, surrogates, beyond U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

/// Control bytes (C0, DEL, C1) and bytes that are not valid UTF-8 as \xNN;
/// with keep_newlines, '\n' and '\t' stay (for multi-line messages).
std::string escape_text(std::string_view text, bool keep_newlines = false);

/// '&', '<', '>' and '"' as XML's entities, for text and attribute values
/// in SVG and HTML (the pictures of organisms/, reports/ and sim/).
std::string escape_xml(std::string_view text);

}  // namespace morphcheck::organisms
