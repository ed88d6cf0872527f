#include "liveness_options.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "commands.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::cli {

LivenessSelection split_liveness(const std::string& list, const std::string& fairness) {
  LivenessSelection s;
  const auto f = checker::parse_fairness(fairness);
  if (!f) throw InputError(fmt::format("unknown --fairness '{}': expected none, weak or strong", fairness));
  s.fairness = *f;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    std::size_t end = list.find(',', begin);
    if (end == std::string::npos) end = list.size();
    const std::string word = list.substr(begin, end - begin);
    if (word == checker::kAlwaysAssemblable) {
      s.always_assemblable = true;
    } else if (word == checker::kEventuallyAssembled) {
      s.eventually_assembled = true;
    } else {
      s.safety += (s.safety.empty() ? "" : ",") + word;
    }
    begin = end + 1;
  }
  return s;
}

checker::PropertyMask safety_mask(const LivenessSelection& selection) {
  if (selection.safety.empty() && selection.any()) return 0;
  try {
    return properties::parse_property_list(selection.safety);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--property: {} (or the liveness properties {}, {})", e.what(),
                                 checker::kAlwaysAssemblable, checker::kEventuallyAssembled));
  }
}

std::optional<checker::LivenessResult> run_liveness(const checker::ProtocolSystem& system, const checker::CheckDef& def,
                                                    const LivenessSelection& selection, bool metrics) {
  if (!selection.any()) return std::nullopt;
  return checker::check_liveness(system, def, liveness_def(selection, def, metrics));
}

checker::LivenessDef liveness_def(const LivenessSelection& selection, const checker::CheckDef& def, bool metrics) {
  checker::LivenessDef what;
  what.always_assemblable = selection.always_assemblable;
  what.eventually_assembled = selection.eventually_assembled;
  what.fairness = selection.fairness;
  what.metrics = metrics;
  what.want_traces = def.want_traces;
  return what;
}

}  // namespace morphcheck::cli
