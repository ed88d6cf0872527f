#pragma once
// Turns a counterexample of the abstract model into a Trace, giving free
// robots concrete identities (f1, f2, ...) although the search stored only
// how many robots were in each local state.

#include <string>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

Trace build_trace(const checker::ProtocolSystem& system, const checker::Counterexample& cx,
                  properties::PropertyId property, const std::string& shape_name);

}  // namespace morphcheck::reports
