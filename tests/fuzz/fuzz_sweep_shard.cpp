// libFuzzer harness: the sweep shard reader (reports/sweep_report.hpp,
// sweep_from_json), which `merge` runs on every shard, and the merge's
// partition proof behind it. Any input either reads as a report that
// prints, writes back and reads again the same, and merges (alone, or
// with itself: twice the same shard is refused), or raises
// SweepFormatError with a message free of control bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "morphcheck/reports/sweep_report.hpp"

namespace {

void expect_printable(const std::string& text, bool newlines) {
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 && !(newlines && c == '\n')) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphcheck::reports;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SweepReport report;
  try {
    report = sweep_from_json(text, "fuzz.json");
  } catch (const SweepFormatError& e) {
    expect_printable(e.what(), false);
    return 0;
  }
  const std::string json = sweep_to_json(report);
  try {
    if (sweep_to_json(sweep_from_json(json, "again.json")) != json) __builtin_trap();
  } catch (const SweepFormatError&) {
    __builtin_trap();  // what the reader accepted, written back, must read again
  }
  expect_printable(sweep_to_text(report), true);
  (void)sweep_to_markdown(report);
  (void)summarize(report);
  (void)exit_code_for(report);
  try {
    const SweepReport merged = merge_sweeps({report});
    expect_printable(sweep_to_text(merged), true);
  } catch (const SweepFormatError& e) {
    expect_printable(e.what(), false);
  }
  try {
    (void)merge_sweeps({report, report});
    __builtin_trap();  // a shard given twice never partitions a matrix
  } catch (const SweepFormatError& e) {
    expect_printable(e.what(), false);
  }
  return 0;
}
