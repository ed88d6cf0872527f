#pragma once
// Shared by the reduction tests (partial-order, mirror symmetry): every
// counterexample a search reports is a run of the full model that ends in
// its violation, as `morphcheck trace` checks it (built, written as JSON,
// read back and replayed step by step).

#include <gtest/gtest.h>

#include <string>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/properties/property.hpp"
#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_builder.hpp"
#include "morphcheck/reports/trace_verify.hpp"

namespace morphcheck::testing {

inline void expect_traces_verify(const checker::ProtocolSystem& system, const checker::CheckResult& result,
                                 const std::string& shape) {
  for (const auto& o : result.outcomes) {
    if (o.verdict != checker::Verdict::Violated) continue;
    ASSERT_TRUE(o.trace);
    const auto p = static_cast<properties::PropertyId>(o.property);
    SCOPED_TRACE(std::string(properties::info(p).name));
    const reports::Trace built = reports::build_trace(system, *o.trace, p, shape);
    const reports::Trace t = reports::trace_from_json(reports::trace_to_json(built), "t.json");
    const reports::TraceVerification v = reports::verify_trace(t, "t.json");
    EXPECT_TRUE(v.summary.starts_with("verified: ")) << v.summary;
  }
}

}  // namespace morphcheck::testing
