#pragma once
// Text from the user (a shape's path, name or sequence, option words) is
// written into the header comment of a generated model, which SPIN and
// then the C compiler read. It must not be able to end that comment: a `*/`
// in a path would make what follows it code compiled into pan.

#include <string>
#include <string_view>

namespace morphcheck::promela::detail {

/// `text` as it may stand inside a /* ... */ comment on one line: printable
/// ASCII is kept, except that '\\', the '/' after a '*', the '*' before a '/'
/// and the '?' of "??" (a trigraph) are written as \xNN, as is every other
/// byte (newlines and control bytes included).
std::string comment_text(std::string_view text);

}  // namespace morphcheck::promela::detail
