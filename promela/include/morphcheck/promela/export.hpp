#pragma once
// A Promela model of one instance of the abstract model, for SPIN
// (docs/promela.md). It is generated from the model's own successor
// function, not written by hand: every step of the model is tabulated by
// its footprint (the site whose face the step concerns, the records of the
// sites of that face's recruiter and child, every free robot, and the
// organism's count and docked-node mask), which is all a step reads or
// writes. Each footprint that occurs becomes one guarded `d_step` over the
// same state variables the model packs (one byte per site record, one code
// per free-robot slot), so SPIN's full search stores exactly the states
// `check` stores. Tabulation checks that the footprint determines the
// steps: two states with the same footprint must have the same steps there,
// or the export refuses.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/result.hpp"
#include "morphcheck/properties/property.hpp"

namespace morphcheck::promela {

inline constexpr int kFormatVersion = 1;       // morphcheck-promela (the .pml header)
inline constexpr int kMapFormatVersion = 1;    // morphcheck-promela-map (the side map, JSON)

/// The instance cannot be exported (too many states, a footprint that does
/// not determine a step).
class ExportError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ExportDef {
  properties::PropertyMask properties = properties::kAllSafety;  // which become assertions / invalid end states
  std::uint64_t max_states = 2'000'000;  // the tabulation explores the instance; beyond this it refuses
  std::string instance_text;             // one line naming the instance, for the header comment
  std::string options_json = "{}";       // the command's options, copied into the map (import-trail rebuilds the instance)
};

/// One tabulated step: in a state with this footprint, this change.
struct Entry {
  int site = 0;
  std::vector<std::int64_t> key;     // the footprint's values (see tabulate.cpp)
  std::vector<std::int64_t> effect;  // the values after the step, then the property bits
  std::uint64_t label = 0;           // the first model label seen for it (packed), for people
  /// Whether the step was seen to end the run (its successor complete or
  /// off target: bit 1) or not (bit 0). That depends on nodes outside the
  /// footprint, so the Promela model tests it (two commands when both occur).
  std::uint8_t ends = 0;
};

struct Export {
  std::string promela;   // the model, with its header comment
  std::string map_json;  // morphcheck-promela-map: entry id -> footprint and effect, to read `spin -t` back
  std::uint64_t states = 0;        // what `check` stores for this instance (the tabulation's count)
  std::uint64_t transitions = 0;   // the model's transitions (self-loops included)
  std::uint64_t entries = 0;       // guarded commands in the Promela model
  // From the rules (export_promela_rules): states and transitions are 0 (unknown: nothing is explored).
  std::uint64_t variables = 0;     // state variables declared (sites and counters that change)
  std::uint64_t constants = 0;     // counters and sites no command changes (left out of the model)
  std::uint64_t jumps = 0;         // commands that end the run (a goto to the end label)
};

/// Tabulates `system`'s model and writes the Promela text and the map.
Export export_promela(const checker::ProtocolSystem& system, const ExportDef& def);

inline constexpr int kRulesFormatVersion = 1;     // morphcheck-promela-rules (the .pml header of --from rules)
inline constexpr int kRulesMapFormatVersion = 1;  // morphcheck-promela-rules-map (its side map, JSON)

/// The Promela model written from the Z3 engine's transition system at the
/// instance's K (checker/symbolic_rules.hpp), not from a search: one
/// d_step per rule, over one byte per site code and one counter per
/// free-robot code (docs/promela.md, "From the rules"). SPIN's full search
/// explores it on its own. Throws ExportError for the instances the
/// encoding refuses (the reason in the message). `max_states` is unused.
Export export_promela_rules(const checker::ProtocolSystem& system, const ExportDef& def);

/// A SPIN counterexample read back: the model's path it stands for.
struct ImportedTrail {
  checker::Counterexample path;
  properties::PropertyId property = properties::PropertyId::NoDeadlock;  // what the last state or step violates
};

/// Reads the `MC <id>` lines that `spin -t` prints for each step of a trail
/// and replays them on the model from its initial state, step by step
/// (each id must match exactly one successor of the current state). Either
/// map: a rules map (morphcheck-promela-rules-map) rebuilds the rules, and
/// each id's command, applied to the current state, must give the counter
/// view of one of the model's successors.
/// Throws ExportError naming the step that does not fit.
ImportedTrail import_trail(const checker::ProtocolSystem& system, const std::string& map_json,
                           const std::string& spin_output, properties::PropertyMask properties);

}  // namespace morphcheck::promela
