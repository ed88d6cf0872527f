#include "sweep_mirror.hpp"

#include <fmt/format.h>

#include <string>
#include <unordered_map>

#include "morphcheck/organisms/mirror.hpp"

namespace morphcheck::cli {

std::vector<std::optional<std::size_t>> mirror_representatives(const std::vector<organisms::Tree>& shapes) {
  std::unordered_map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < shapes.size(); ++i) first.emplace(shapes[i].sequence(), i);
  std::vector<std::optional<std::size_t>> rep(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const auto it = first.find(organisms::mirror_image(shapes[i]).sequence());
    if (it != first.end() && it->second < i) rep[i] = it->second;
  }
  return rep;
}

bool mirror_symmetric(const checker::SweepConfig& config) { return config.strategy == "multiple"; }

void take_mirror_outcome(const checker::SweepCase& representative, checker::SweepCase& twin) {
  const std::string mirror = representative.sequence.empty() ? "seed" : representative.sequence;
  twin.status = representative.status;
  twin.verdicts = representative.verdicts;
  twin.property = representative.property;
  // The representative's reason names its own robots and faces: say whose it is.
  twin.reason = representative.reason.empty() ? "" : fmt::format("as its mirror image {}: {}", mirror, representative.reason);
  twin.trace_file.clear();
  twin.states = representative.states;
  twin.seconds = 0;
  twin.mirror_of = mirror;
  twin.stopped_when_decided = representative.stopped_when_decided;
  twin.states_up_to_mirror = representative.states_up_to_mirror;
}

}  // namespace morphcheck::cli
