// simulate's physical monitors: the shared checks (physical_checks.cpp) after
// every control period, a violation reported when it starts.
#include "morphcheck/sim/physical_monitor.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "morphcheck/sim/experiment.hpp"
#include "physical_checks.hpp"

namespace morphcheck::sim {

struct PhysicalMonitor::Impl {
  const Experiment& x;
  std::vector<RobotView> views;
  std::vector<PhysicalFinding> last;   // what was seen at the previous period
  std::vector<PhysicalViolation> violations;
  std::uint64_t periods = 0;

  explicit Impl(const Experiment& e) : x(e) {
    for (BodyId b = 0; b < static_cast<BodyId>(x.config().robots); ++b) {
      views.push_back({fmt::format("robot {}", b), b, &x.controller(b)});  // as simulate's events name them
    }
  }
};

PhysicalMonitor::PhysicalMonitor(const Experiment& experiment) : impl_(std::make_unique<Impl>(experiment)) {}
PhysicalMonitor::~PhysicalMonitor() = default;

void PhysicalMonitor::observe() {
  Impl& s = *impl_;
  const World& w = s.x.world();
  std::vector<PhysicalFinding> now = double_dockings(w, s.views);
  for (PhysicalFinding& f : overlaps(w, s.views)) now.push_back(std::move(f));
  ++s.periods;
  for (const PhysicalFinding& f : now) {
    // Reported once while it lasts: the same property and bodies seen the period before.
    const bool ongoing = std::any_of(s.last.begin(), s.last.end(), [&](const PhysicalFinding& g) {
      return g.property == f.property && g.bodies == f.bodies;
    });
    if (!ongoing) s.violations.push_back({w.time_s(), s.x.cycle(), f.property, f.bodies, f.what});
  }
  s.last = std::move(now);
}

const std::vector<PhysicalViolation>& PhysicalMonitor::violations() const { return impl_->violations; }
std::uint64_t PhysicalMonitor::periods_checked() const { return impl_->periods; }
double PhysicalMonitor::overlap_tolerance_m() const { return sim::overlap_tolerance_m(impl_->x.world().def()); }

}  // namespace morphcheck::sim
