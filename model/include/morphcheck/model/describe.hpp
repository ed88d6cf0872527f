#pragma once
// Words for one transition: who acted, its state before and after, the event
// and the messages, as a counterexample shows them (docs/model-semantics.md, "Properties").

#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"

namespace morphcheck::model {

struct MessageNote {
  Message kind = Message::None;
  std::string sender;
  std::string receiver;
  bool delivered = true;
};

struct StepNote {
  bool by_free_robot = false;
  std::uint16_t free_code_before = 0;  // the acting free robot's code
  std::uint16_t free_code_after = 0;   // 0 when it joined the organism
  NodeId node = organisms::kNoNode;    // the acting organism robot, or the node a free robot became
  std::string before;
  std::string after;
  std::string event;
  std::vector<MessageNote> messages;
};

/// Whether the step is taken by a free robot (its actor is a free-robot code),
/// else by the organism (its actor is a node). A lost copy is a free robot's
/// except a lost copy of MSG-OrganismInfo, which the newcomer, already a node
/// of the organism, waits for.
bool taken_by_free_robot(const Label& label);
/// "robot 2's back face"-style name of a site.
std::string site_name(const AbstractModel& m, int s);
/// The organism-mode state of a robot, as Fig. 4 names it.
std::string organism_state(const AbstractModel& m, const Decoded& d, NodeId node);
/// Describes `label` taken in `before`; `actor` is the concrete name the
/// caller gives the acting free robot.
StepNote describe_step(const AbstractModel& m, const Decoded& before, const Label& label, std::string_view actor);

}  // namespace morphcheck::model
