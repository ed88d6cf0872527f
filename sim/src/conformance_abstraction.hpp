#pragma once
// Internal to the conformance monitor: the abstraction of a running
// experiment into the abstract model's terms, and when a model state shows
// what was observed. What is observed and what is left to the model (the
// messages in flight, the site a robot in LocateBeacon heads for, the cell a
// stalled robot keeps) is explained in docs/simulation.md, "Conformance".
#include <cstdint>
#include <string>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/sim/experiment.hpp"

namespace morphcheck::sim::conformance {

/// An observed free-robot record: state (3 bits), granted, releasing,
/// latched, dead, then 1 + the site for robots aligning or docking (0: the
/// site is the model's to choose).
using FreeKey = std::uint16_t;
FreeKey free_key(model::SwarmState state, bool granted, bool releasing, bool locked, bool dead, int site);
/// The key of a model record: what of it a physical run shows.
FreeKey free_key(const model::FreeRobot& f);
/// The observed part of a site record: its face and child phase (a lost
/// organism info looks like one still awaited); the messages in flight are the model's.
std::uint8_t site_key(const model::SiteState& s);

struct FreeView {
  BodyId body = kNoBody;
  FreeKey key = 0;
  // The controller's counts of MSG-Expelling obeyed and stalls, which say
  // why a robot left Alignment or Docking (they change only with its state).
  int expelled = 0;
  int stalled = 0;
  int gave_up = 0;  // of the stalls, the stuck-docking give-ups
  friend bool operator==(const FreeView&, const FreeView&) = default;
};

struct Observation {
  std::vector<std::uint8_t> sites;  // site_key per candidate site
  std::vector<FreeView> free;       // every robot in swarm mode, by body
  std::string problem;              // what the model cannot represent at all (a lock on a face it has no site for, ...)
  friend bool operator==(const Observation&, const Observation&) = default;
};

/// Observed keys and their counts, sorted by key: what a model state's
/// multiset of free robots is compared with.
struct KeyCount {
  FreeKey key = 0;
  int count = 0;
  friend bool operator==(const KeyCount&, const KeyCount&) = default;
};
std::vector<KeyCount> key_counts(const Observation& o);

/// The observation of the model's initial state: the seed alone, every face closed, everyone flocking.
Observation initial_observation(const model::AbstractModel& m, const Experiment& x);

/// Per cycle: which robot is which node (from the welds), and the sites of
/// robots aligning or docking (fixed when they enter the state).
class Abstraction {
 public:
  Abstraction(const Experiment& x, const model::AbstractModel& m, BodyId seed);
  Observation observe();
  /// The body standing for target node `node` (kNoBody: none yet).
  BodyId body_of(organisms::NodeId node) const { return node_body_[node]; }

 private:
  void map_organism();
  /// The site it aligns at (aligning: lit sites only) or docks at, from its pose; -1: none.
  int measure_site(BodyId robot, bool aligning) const;
  FreeView view_of(BodyId robot, Observation& o);

  const Experiment& x_;
  const model::AbstractModel& m_;
  BodyId seed_;
  std::vector<BodyId> node_body_;                  // node -> body
  std::vector<int> locked_site_;                   // body -> site whose filled face holds it, or -1
  std::vector<int> site_of_;                       // body -> the site it aligns or docks at (sticky)
  std::vector<model::SwarmState> state_of_;        // body -> its core state at the last observation
};

/// Whether model state `d` shows what was observed (`counts` = key_counts(o)).
bool matches(const model::AbstractModel& m, const model::Decoded& d, const Observation& o, const std::vector<KeyCount>& counts);

/// The observation in words: faces, children, free robots not flocking.
std::string describe(const model::AbstractModel& m, const Observation& o);
/// What changed, and which robots: their records before and after.
std::string describe_changes(const model::AbstractModel& m, const Observation& before, const Observation& after,
                             std::vector<BodyId>& robots);

}  // namespace morphcheck::sim::conformance
