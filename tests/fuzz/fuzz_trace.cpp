// libFuzzer harness: the trace reader (reports/trace.hpp). Any input either
// reads as a trace that prints (bounded: no drawing blows up), writes back
// and reads again, or raises TraceFormatError with a message free of
// control bytes.

#include <cstddef>
#include <cstdint>
#include <stdexcept>  // trace.hpp uses std::runtime_error without including it
#include <string>

#include "morphcheck/reports/trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::reports;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Trace trace = trace_from_json(text, "fuzz.json");
    const std::string printed = trace_to_text(trace);
    for (const char c : printed) {
      if (static_cast<unsigned char>(c) < 0x20 && c != '\n') __builtin_trap();
    }
    // Printing is linear in the input (drawings are bounded).
    if (printed.size() > 64 * (size + 1024)) __builtin_trap();
    const Trace again = trace_from_json(trace_to_json(trace), "again.json");
    if (again.steps.size() != trace.steps.size()) __builtin_trap();
  } catch (const TraceFormatError& e) {
    for (const char c : std::string(e.what())) {
      if (static_cast<unsigned char>(c) < 0x20) __builtin_trap();
    }
  }
  return 0;
}
