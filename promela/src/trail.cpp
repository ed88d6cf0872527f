// Reads a SPIN counterexample back into the model: `spin -t` replays the
// trail and prints `MC <id>` for each d_step it takes; each id names a
// tabulated step (footprint and effect, in the map), and the model's own
// successor function must offer exactly that step in the current state.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "footprint.hpp"
#include "morphcheck/organisms/text_escape.hpp"
#include "morphcheck/promela/export.hpp"
#include "rules_trail.hpp"
#include "trail_walk.hpp"

namespace morphcheck::promela {

namespace {

/// A map's list of whole numbers, read whole: get<std::int64_t> of a float
/// such as 3.3e52 is undefined behaviour (found by fuzz_map, issue 27).
detail::Values whole_numbers(const nlohmann::json& list, const char* what, std::size_t id) {
  if (!list.is_array()) throw ExportError(fmt::format("step MC {}: its {} in the map is not a list of whole numbers", id, what));
  detail::Values out;
  for (const nlohmann::json& v : list) {
    if (!v.is_number_integer()) throw ExportError(fmt::format("step MC {}: its {} in the map holds {}, not a whole number", id, what,
                                                               organisms::escape_text(v.dump())));
    out.push_back(v.get<std::int64_t>());
  }
  return out;
}

ImportedTrail read_trail(const checker::ProtocolSystem& system, const nlohmann::json& map, const std::string& spin_output,
                         properties::PropertyMask properties) {
  using detail::Values;
  const model::AbstractModel& m = system.model();
  if (!map.is_object()) throw ExportError("the map is not a morphcheck-promela-map: not a JSON object");
  if (map.value("format", "") == "morphcheck-promela-rules-map") return detail::import_rules_trail(system, map, spin_output, properties);
  if (map.value("format", "") != "morphcheck-promela-map" || !(map.contains("version") && map.at("version") == kMapFormatVersion)) {
    throw ExportError(fmt::format("not a morphcheck-promela-map version {} file", kMapFormatVersion));
  }
  const nlohmann::json& entries = map.at("entries");
  const detail::Footprint fp(m);

  return detail::walk_trail(system, spin_output, properties,
                            [&](int line_no, std::size_t id, const std::vector<std::uint64_t>&, const model::Decoded& d,
                                const std::vector<detail::TrailCandidate>& successors) {
    if (id >= entries.size()) throw ExportError(fmt::format("line {}: step MC {} is not in the map ({} entries)", line_no, id, entries.size()));
    const nlohmann::json& entry = entries[id];
    // Read whole (get<int> wraps): a site the model does not have is no entry of its map.
    const nlohmann::json& site = entry.at("site");
    if (!site.is_number_unsigned() || site.get<std::uint64_t>() >= m.sites().size()) {
      throw ExportError(fmt::format("step MC {}: its site {} is not one of the model's {} sites", id, site.dump(), m.sites().size()));
    }
    const int s = static_cast<int>(site.get<std::uint64_t>());
    const Values key = whole_numbers(entry.at("key"), "key", id);
    const Values effect = whole_numbers(entry.at("effect"), "effect", id);
    if (fp.key(d, s) != key) {
      throw ExportError(fmt::format("line {}: step MC {} does not apply here: the state's footprint at site {} is not its own",
                                    line_no, id, s));
    }
    for (std::size_t k = 0; k < successors.size(); ++k) {
      const detail::TrailCandidate& c = successors[k];
      if (c.label.site == s && fp.effect(d, c.decoded, s, c.step_bits, c.state_bits) == effect) return k;
    }
    throw ExportError(fmt::format("line {}: the model has no step MC {} in this state", line_no, id));
  });
}

}  // namespace

ImportedTrail import_trail(const checker::ProtocolSystem& system, const std::string& map_json, const std::string& spin_output,
                           properties::PropertyMask properties) {
  nlohmann::json map;
  try {
    map = nlohmann::json::parse(map_json);
  } catch (const nlohmann::json::exception& e) {
    throw ExportError(fmt::format("the map is not JSON: {}", organisms::escape_text(e.what())));
  }
  // A map of the wrong shape (an entry that is no object, a key that is no
  // list of numbers) is bad input like any other, not a library exception
  // (issue 27: `import-trail` exited 1, "failed: [json.exception.type_error.305]").
  try {
    return read_trail(system, map, spin_output, properties);
  } catch (const nlohmann::json::exception& e) {
    throw ExportError(fmt::format("the map is not a morphcheck-promela-map: {}", organisms::escape_text(e.what())));
  }
}

}  // namespace morphcheck::promela
