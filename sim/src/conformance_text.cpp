// Words for what the conformance monitor saw and for the model's rules.

#include <fmt/format.h>

#include "conformance_abstraction.hpp"
#include "morphcheck/model/describe.hpp"
#include "morphcheck/sim/conformance.hpp"

namespace morphcheck::sim {

namespace conformance {

namespace {

std::string site_text(const model::AbstractModel& m, int s, std::uint8_t key) {
  const auto status = static_cast<model::FaceStatus>(key & 7);
  const auto child = static_cast<model::ChildPhase>(key >> 4);
  std::string out = fmt::format("{} {}", model::site_name(m, s), model::to_string(status));
  if (key & 8) out += " (beacon)";
  if (child != model::ChildPhase::None) out += fmt::format(", child {}", model::to_string(child));
  return out;
}

std::string free_text(const model::AbstractModel& m, FreeKey key) {
  std::string out(model::to_string(static_cast<model::SwarmState>(key & 7)));
  if (key & 8) out += " (granted)";
  if (key & 16) out += " (releasing)";
  if (key & 32) out += " (latched)";
  if (key & 64) out += " (dead)";
  if (const int site = (key >> 7) - 1; site >= 0) out += " at " + model::site_name(m, site);
  return out;
}

}  // namespace

std::string describe(const model::AbstractModel& m, const Observation& o) {
  std::string out;
  const model::SiteState closed;
  for (std::size_t s = 0; s < o.sites.size(); ++s) {
    if (o.sites[s] == site_key(closed)) continue;
    out += (out.empty() ? "" : "; ") + site_text(m, static_cast<int>(s), o.sites[s]);
  }
  if (out.empty()) out = "every face closed";
  int flocking = 0;
  const FreeKey flock = free_key(model::SwarmState::Flocking, false, false, false, false, -1);
  for (const FreeView& v : o.free) {
    if (v.key == flock) {
      ++flocking;
      continue;
    }
    out += fmt::format("; body {} {}", v.body, free_text(m, v.key));
  }
  out += fmt::format("; {} flocking", flocking);
  if (!o.problem.empty()) out += "; " + o.problem;
  return out;
}

std::string describe_changes(const model::AbstractModel& m, const Observation& before, const Observation& after,
                             std::vector<BodyId>& robots) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  for (std::size_t s = 0; s < after.sites.size(); ++s) {
    if (s < before.sites.size() && before.sites[s] == after.sites[s]) continue;
    add(fmt::format("{} -> {}", s < before.sites.size() ? site_text(m, static_cast<int>(s), before.sites[s]) : "?",
                    site_text(m, static_cast<int>(s), after.sites[s])));
  }
  std::size_t i = 0, j = 0;
  while (i < before.free.size() || j < after.free.size()) {
    const BodyId a = i < before.free.size() ? before.free[i].body : kNoBody;
    const BodyId b = j < after.free.size() ? after.free[j].body : kNoBody;
    if (a == b) {
      if (before.free[i].key != after.free[j].key) {
        robots.push_back(a);
        std::string why;
        if (after.free[j].expelled != before.free[i].expelled) why = " (heard MSG-Expelling)";
        if (after.free[j].stalled != before.free[i].stalled) why = " (stalled: the stall detector)";
        if (after.free[j].gave_up != before.free[i].gave_up) why = " (the stuck-docking give-up: no lock for 10 s)";
        add(fmt::format("body {}: {} -> {}{}", a, free_text(m, before.free[i].key), free_text(m, after.free[j].key), why));
      }
      ++i;
      ++j;
    } else if (a < b) {
      robots.push_back(a);
      add(fmt::format("body {}: {} -> organism", a, free_text(m, before.free[i].key)));
      ++i;
    } else {
      robots.push_back(b);
      add(fmt::format("body {}: organism -> {}", b, free_text(m, after.free[j].key)));
      ++j;
    }
  }
  if (!after.problem.empty()) add(after.problem);
  return out;
}

}  // namespace conformance

std::string conformance_rule_name(const model::Label& label, const model::FreeRobot* actor) {
  using model::StepKind;
  std::string name(model::step_kind_name(label.kind));
  // Whose step it is tells a jostle in Docking from one at the approach cell.
  if (actor && (label.kind == StepKind::Stall || label.kind == StepKind::Die || label.kind == StepKind::SenseLock)) {
    name += fmt::format(":{}", model::to_string(actor->robot.state));
  }
  if (label.kind == StepKind::CopyLost) name += fmt::format(":{}", model::wire_name(label.message));
  if (!label.delivered && label.kind != StepKind::CopyLost) name += ":lost";
  if (label.stale) name += ":stale";
  if (label.crosstalk) name += ":crosstalk";
  if (label.kind == StepKind::ReceiveDockingReady) {
    if (!label.lock_closed) name += ":lock-failed";
    if (label.phantom) name += ":phantom";
    if (!label.in_position) name += ":not-in-position";
    if (label.pushed > 0) name += ":pushed";
    if (label.lost_link > 0) name += ":link-lost";
  }
  return name;
}

}  // namespace morphcheck::sim
