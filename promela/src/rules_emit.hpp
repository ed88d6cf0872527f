#pragma once
// The Promela text of the Z3 engine's rules (export_promela_rules): the
// variables' names and the loop of guarded commands, which the trail reader
// also rebuilds to check that a map belongs to the rules it is read with.

#include <cstdint>
#include <string>

#include "morphcheck/checker/symbolic_rules.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::promela::detail {

/// `s<site>` for a site's code, `n<code>` for a free code's counter.
std::string rule_variable(const checker::SymbolicRules& r, int v);

struct RulesLoop {
  std::string text;      // the `do ... od` options, one line per d_step
  std::uint64_t jumps = 0;
  int temps = 0;         // temporaries a parallel assignment needs (the most in one command)
};
/// One d_step per command (two when Z3 cannot tell whether the step ends the run).
RulesLoop rules_loop(const checker::SymbolicRules& r, properties::PropertyMask properties);

/// FNV-1a, 64 bits, hex: the map's fingerprint of the loop.
std::string digest(const std::string& text);

}  // namespace morphcheck::promela::detail
