#pragma once
// What protocol is run: the recruitment strategy, the protocol variant and,
// for testing the checker, an optional planted bug (a "mutant").

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace morphcheck::model {

/// Paper §4.2 (one face open at a time, in recruitmentNodeList order) or
/// §4.3 (every robot opens all faces its sequence has branches for).
enum class Strategy { SingleEntry, MultipleEntries };

/// `paper`: as the paper writes it, gaps included. `hardened`: one-shot IR
/// messages retransmitted until acknowledged, the recruiter grants its face
/// to one robot, stalled robots release their grant (docs/protocol-variants.md).
enum class Variant { Paper, Hardened };

/// Bugs planted on purpose, so tests can show the checker catches them.
enum class Mutation {
  None,
  BeaconStaysOn,     // the recruiter never switches the beacon off after the lock
  WrongBranch,       // multiple entries: a child is handed its sibling's branch
  IdOffByOne,        // single entry: a newcomer takes sortedNodeList[count], not [count - 1]
  MissingTurnGuard,  // single entry: a robot opens every face it is listed for, ignoring the count
  LockOnInRange,     // paper: the recruiter locks on MSG-InRange, before the robot is in the docking position
  DeafWhilePaused,   // paper: the recruiter locks on MSG-DockingReady only while broadcasting, not while T_i pauses it
  BeaconOffOnPause,  // paper: pausing MSG-Recruitment on MSG-InRange switches the beacon off too, until T_i runs out
};

struct ProtocolDef {
  Strategy strategy = Strategy::MultipleEntries;
  Variant variant = Variant::Paper;
  Mutation mutation = Mutation::None;
};

std::string_view to_string(Strategy s);
std::string_view to_string(Variant v);
std::string_view to_string(Mutation m);
/// Parsers for command-line words; nullopt when the word is unknown.
std::optional<Strategy> parse_strategy(std::string_view word);
std::optional<Variant> parse_variant(std::string_view word);
std::optional<Mutation> parse_mutation(std::string_view word);
std::vector<std::string> variant_names();
std::vector<std::string> mutation_names();

}  // namespace morphcheck::model
