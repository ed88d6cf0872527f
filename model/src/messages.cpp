#include "morphcheck/model/messages.hpp"

namespace morphcheck::model {

std::string_view to_string(Message m) {
  switch (m) {
    case Message::None: return "none";
    case Message::Recruitment: return "recruitment";
    case Message::InRange: return "in-range";
    case Message::Expelling: return "expelling";
    case Message::DockingReady: return "docking-ready";
    case Message::UnDocked: return "undocked";
    case Message::Grant: return "grant";
    case Message::Release: return "release";
    case Message::NewRobotAttached: return "new-robot-attached";
    case Message::OrganismInfo: return "organism-info";
    case Message::ReleaseAck: return "release-ack";
  }
  return "?";
}

std::string_view wire_name(Message m) {
  switch (m) {
    case Message::None: return "";
    case Message::Recruitment: return "MSG-Recruitment";
    case Message::InRange: return "MSG-InRange";
    case Message::Expelling: return "MSG-Expelling";
    case Message::DockingReady: return "MSG-DockingReady";
    case Message::UnDocked: return "MSG-UnDocked";
    case Message::Grant: return "MSG-Grant";
    case Message::Release: return "MSG-Release";
    case Message::NewRobotAttached: return "MSG-NewRobotAttached";
    case Message::OrganismInfo: return "organism-info";
    case Message::ReleaseAck: return "MSG-ReleaseAck";
  }
  return "?";
}

bool is_bus_message(Message m) { return m == Message::NewRobotAttached || m == Message::OrganismInfo; }

}  // namespace morphcheck::model
