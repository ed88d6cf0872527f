#pragma once
// Messages reach the terminal only escaped (organisms/text_escape.hpp has
// the one rule every library shares).

#include "morphcheck/organisms/text_escape.hpp"

namespace morphcheck::cli {

using organisms::escape_text;

}  // namespace morphcheck::cli
