// libFuzzer harness: the trace verifier (reports/trace_verify.hpp) behind
// the trace reader. Any input either reads and verifies (or stops at a
// limit, saying so), or raises TraceFormatError (TraceMismatchError
// included) with a message free of control bytes; nothing else escapes.
// Each execution is kept cheap: small shapes, few robots and steps, and a
// low exploration limit, so that the fuzzer spends its time on the checks
// and not in the model's state space.

#include <cstddef>
#include <cstdint>
#include <string>

#include "morphcheck/reports/trace.hpp"
#include "morphcheck/reports/trace_verify.hpp"

namespace {

void expect_printable(const std::string& text) {
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::reports;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Trace trace = trace_from_json(text, "fuzz.json");
    if (trace.config.sequence.size() > 8 || trace.config.free_robots > 2 || trace.steps.size() > 64) return 0;
    TraceVerifyLimits limits;
    limits.max_states = 2000;
    limits.max_runs = 16;
    const TraceVerification v = verify_trace(trace, "fuzz.json", limits);
    expect_printable(v.summary);
    if (v.summary.rfind(v.complete ? "verified: " : "unverified: limit: ", 0) != 0) __builtin_trap();
  } catch (const TraceFormatError& e) {
    expect_printable(e.what());
  }
  return 0;
}
