#include "morphcheck/model/faults.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace morphcheck::model {

namespace {

constexpr Message kLossyKinds[] = {Message::InRange, Message::DockingReady, Message::Expelling,
                                   Message::Recruitment, Message::Grant, Message::Release};

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

bool sent_by(Variant v, Message m) {
  return v == Variant::Hardened || (m != Message::Grant && m != Message::Release);
}

}  // namespace

bool FaultSet::any() const {
  for (bool b : ir_loss) if (b) return true;
  return bus_loss || stall || dock_fail || crosstalk || death || jostle;
}

FaultSet parse_faults(std::string_view list) {
  FaultSet faults;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string_view word = trim(list.substr(start, comma == std::string_view::npos ? list.npos : comma - start));
    start = (comma == std::string_view::npos) ? list.size() + 1 : comma + 1;
    if (word.empty() || word == "none") continue;
    if (word == "bus-loss") { faults.bus_loss = true; continue; }
    if (word == "stall") { faults.stall = true; continue; }
    if (word == "dock-fail") { faults.dock_fail = true; continue; }
    if (word == "crosstalk") { faults.crosstalk = true; continue; }
    if (word == "death") { faults.death = true; continue; }
    if (word == "jostle") { faults.jostle = true; continue; }
    if (word == "ir-loss") {
      for (Message m : kLossyKinds) faults.ir_loss[static_cast<int>(m)] = true;
      faults.ir_loss_all = true;
      continue;
    }
    if (word.starts_with("ir-loss:")) {
      const std::string_view kind = word.substr(8);
      bool found = false;
      for (Message m : kLossyKinds) {
        if (to_string(m) == kind) { faults.ir_loss[static_cast<int>(m)] = true; found = true; }
      }
      if (!found) {
        throw std::invalid_argument(fmt::format(
            "unknown message kind '{}' in fault '{}': expected one of in-range, docking-ready, expelling, "
            "recruitment, grant, release", kind, word));
      }
      continue;
    }
    throw std::invalid_argument(fmt::format(
        "unknown fault '{}': expected none, ir-loss, ir-loss:KIND, bus-loss, stall, dock-fail, crosstalk, death or jostle",
        word));
  }
  return faults;
}

FaultSet faults_for(const ProtocolDef& def, FaultSet faults) {
  for (Message m : kLossyKinds) {
    if (!faults.loses(m) || sent_by(def.variant, m)) continue;
    if (!faults.ir_loss_all) {
      throw std::invalid_argument(fmt::format("fault 'ir-loss:{}' cannot happen: the {} variant never sends {}", to_string(m),
                                              to_string(def.variant), wire_name(m)));
    }
    faults.ir_loss[static_cast<int>(m)] = false;
  }
  return faults;
}

std::string to_string(const FaultSet& faults) {
  std::string out;
  auto add = [&](std::string_view w) { if (!out.empty()) out += ','; out += w; };
  if (faults.ir_loss_all) {
    add("ir-loss");
  } else {
    for (Message m : kLossyKinds) if (faults.loses(m)) add(fmt::format("ir-loss:{}", to_string(m)));
  }
  if (faults.bus_loss) add("bus-loss");
  if (faults.stall) add("stall");
  if (faults.dock_fail) add("dock-fail");
  if (faults.crosstalk) add("crosstalk");
  if (faults.death) add("death");
  if (faults.jostle) add("jostle");
  return out.empty() ? "none" : out;
}

}  // namespace morphcheck::model
