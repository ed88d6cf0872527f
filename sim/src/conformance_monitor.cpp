// The conformance monitor: one assembly phase at a time (from the seed's
// choice to the model's complete state, or the order to disassemble), the
// abstract model of the cycle's shape (the capped model of any K: physics
// has far more free robots than a concrete K holds), the set of its states
// consistent with what was seen, and the search for each observed change.

#include <fmt/format.h>

#include <algorithm>
#include <unordered_set>

#include "conformance_abstraction.hpp"
#include "conformance_search.hpp"
#include "morphcheck/sim/conformance.hpp"
#include "morphcheck/model/describe.hpp"
#include "morphcheck/sim/experiment.hpp"

namespace morphcheck::sim {

namespace {

using conformance::Abstraction;
using conformance::Observation;

// Every guard of the model compares a count of free robots with 2 at most,
// so the model of any K capped at 2 is exact for them (docs/checker.md, "Any K").
constexpr int kCap = model::kMinFreeCap;

model::Instance instance_of(const Experiment& x, int shape) {
  model::Instance inst;
  inst.target = x.shapes()[static_cast<std::size_t>(shape)];
  inst.protocol = x.config().protocol;
  inst.faults = x.config().faults;
  inst.free_robots = kCap;
  inst.free_cap = kCap;
  return inst;
}

}  // namespace

struct ConformanceMonitor::Impl {
  const Experiment& x;
  ConformanceOptions options;
  ConformanceReport report;
  std::vector<std::unique_ptr<model::AbstractModel>> models;  // by shape, built when first needed
  std::vector<std::unordered_set<std::uint64_t>> offered;      // by shape: packed labels seen enabled
  std::size_t events_seen = 0;
  bool finished = false;

  // The cycle being checked.
  bool active = false;
  int cycle = 0;
  int shape = 0;
  std::unique_ptr<Abstraction> abstraction;
  std::vector<model::StateWords> beliefs;
  std::unique_ptr<conformance::Explorer> explorer;  // the model's paths from `beliefs`, as far as searched
  Observation explained;                 // the last observation the model explained
  Observation current;                   // the last one seen
  std::optional<Observation> unexplained;  // the first change since `explained` the model did not explain
  double unexplained_s = 0.0;
  int skipped = 0;

  Impl(const Experiment& e, ConformanceOptions o) : x(e), options(std::move(o)) {}

  const model::AbstractModel& model() const { return *models[static_cast<std::size_t>(shape)]; }
  void incomplete(const std::string& why) {
    const std::string text = fmt::format("cycle {}: {}", cycle, why);
    if (std::find(report.incomplete.begin(), report.incomplete.end(), text) == report.incomplete.end()) {
      report.incomplete.push_back(text);
    }
  }

  void start(int shape_index, BodyId seed) {
    cycle = static_cast<int>(x.cycles().size());
    shape = shape_index;
    if (models.size() < x.shapes().size()) {
      models.resize(x.shapes().size());
      offered.resize(x.shapes().size());
    }
    auto& slot = models[static_cast<std::size_t>(shape)];
    try {
      if (!slot) slot = std::make_unique<model::AbstractModel>(instance_of(x, shape));
    } catch (const model::ModelError& e) {
      incomplete(fmt::format("the abstract model cannot represent this instance: {}", e.what()));
      return;
    }
    active = true;
    ++report.cycles_checked;
    abstraction = std::make_unique<Abstraction>(x, model(), seed);
    model::StateWords w{};
    model().initial_state(w.data());
    beliefs = {w};
    explorer.reset();
    explained = conformance::initial_observation(model(), x);
    current = explained;
    unexplained.reset();
    skipped = 0;
  }

  void stop() {
    if (!active) return;
    if (unexplained) record_missing();
    active = false;
    abstraction.reset();
  }

  void record_missing() {
    MissingStep step;
    step.time_s = unexplained_s;
    step.cycle = cycle;
    step.before = conformance::describe(model(), explained);
    step.after = conformance::describe(model(), *unexplained);
    step.changes = conformance::describe_changes(model(), explained, *unexplained, step.robots);
    report.missing.push_back(std::move(step));
    unexplained.reset();
  }

  void check(const Observation& o);
  bool resync(const Observation& o);
};

void ConformanceMonitor::Impl::check(const Observation& o) {
  ++report.changes;
  if (!explorer) {
    conformance::SearchLimits limits;
    limits.max_steps = options.max_steps;
    limits.omit = options.omit;
    limits.offered = &offered[static_cast<std::size_t>(shape)];
    explorer = std::make_unique<conformance::Explorer>(model(), beliefs, std::move(limits));
  }
  const conformance::SearchResult r = explorer->find(o);
  if (!r.limitation.empty()) incomplete(r.limitation);
  if (!r.matched.empty()) {
    report.explained += 1 + static_cast<std::uint64_t>(skipped);
    for (const auto& [label, actor] : r.witness) ++report.taken[conformance_rule_name(label, actor)];
    beliefs = r.matched;
    explorer.reset();
    if (beliefs.size() > static_cast<std::size_t>(options.max_beliefs)) {
      beliefs.resize(static_cast<std::size_t>(options.max_beliefs));
      incomplete(fmt::format("more than {} model states consistent with the run; some were dropped", options.max_beliefs));
    }
    explained = o;
    unexplained.reset();
    skipped = 0;
    model::Decoded d;
    for (const model::StateWords& w : beliefs) {
      model().decode(w.data(), d);
      if (model().complete(d) || model().off_target(d)) {
        ++report.cycles_complete;
        stop();
        return;
      }
    }
    return;
  }
  if (r.gave_up) incomplete(fmt::format("a search passed {} model states", conformance::SearchLimits{}.max_states));
  if (!unexplained) {
    unexplained = o;
    unexplained_s = x.world().time_s();
  }
  // The model's atomic exchanges (a grant, a lock and its news) take physics
  // a few periods: a change may be explained together with the next ones.
  if (++skipped <= options.max_skipped && o.problem.empty()) return;
  record_missing();
  if (!resync(o)) stop();
}

// After a step the model lacks, the check goes on from what is observed now,
// with the parts physics does not show taken from the states before.
bool ConformanceMonitor::Impl::resync(const Observation& o) {
  if (!o.problem.empty()) {
    incomplete("the rest of the cycle is not checked: " + o.problem);
    return false;
  }
  const model::AbstractModel& m = model();
  std::vector<model::StateWords> next;
  model::Decoded d;
  for (const model::StateWords& b : beliefs) {
    m.decode(b.data(), d);
    model::StateWords w = b;
    try {
      for (std::size_t s = 0; s < o.sites.size(); ++s) {
        model::SiteState st = m.site(d, static_cast<int>(s));
        const std::uint8_t key = o.sites[s];
        if (conformance::site_key(st) == key) continue;
        st.face = {static_cast<model::FaceStatus>(key & 7), (key & 8) != 0};
        st.child = static_cast<model::ChildPhase>(key >> 4);
        st.in_range_pending = st.ready_pending = false;
        m.store_site_code(w.data(), static_cast<int>(s), m.site_code(st));
      }
      std::vector<std::uint16_t> codes;
      for (const conformance::FreeView& v : o.free) {
        model::FreeRobot f;
        f.present = true;
        f.robot = {static_cast<model::SwarmState>(v.key & 7), (v.key & 8) != 0, (v.key & 16) != 0};
        f.locked = (v.key & 32) != 0;
        f.dead = (v.key & 64) != 0;
        const int site = (v.key >> 7) - 1;
        f.site = static_cast<std::uint8_t>(std::max(site, 0));
        if (f.robot.state == model::SwarmState::Alignment) f.spot = model::Spot::Approach;
        if (f.robot.state == model::SwarmState::Docking || f.locked) f.spot = model::Spot::DockingPosition;
        codes.push_back(m.free_code(f));
      }
      std::sort(codes.begin(), codes.end(), std::greater<>());
      std::vector<std::uint16_t> capped(model::kMaxFreeSlots, 0);
      int out = 0;
      for (std::size_t i = 0; i < codes.size(); ++i) {
        if (out >= kCap && capped[static_cast<std::size_t>(out - kCap)] == codes[i]) continue;
        if (out >= m.free_slots()) throw std::logic_error("more distinct free-robot records than the capped model holds");
        capped[static_cast<std::size_t>(out++)] = codes[i];
      }
      m.store_free_codes(w.data(), capped.data());
    } catch (const std::logic_error& e) {
      incomplete(fmt::format("the rest of the cycle is not checked: the observed state is not one of the model's ({})", e.what()));
      return false;
    }
    next.push_back(w);
  }
  beliefs = std::move(next);
  explorer.reset();
  explained = o;
  skipped = 0;
  return true;
}

ConformanceMonitor::ConformanceMonitor(const Experiment& experiment, ConformanceOptions options)
    : impl_(std::make_unique<Impl>(experiment, std::move(options))) {}

ConformanceMonitor::~ConformanceMonitor() = default;

void ConformanceMonitor::observe() {
  Impl& s = *impl_;
  if (s.finished) return;
  const auto& events = s.x.events();
  for (; s.events_seen < events.size(); ++s.events_seen) {
    const ExperimentEvent& e = events[s.events_seen];
    if (e.kind == ExperimentEvent::Kind::SeedChosen) {
      s.stop();
      s.start(e.shape < 0 ? 0 : e.shape, e.robot);
    } else if (e.kind == ExperimentEvent::Kind::DisassemblyStarted) {
      s.stop();
    }
  }
  if (!s.active) return;
  Observation o = s.abstraction->observe();
  if (o == s.current) return;
  s.current = o;
  s.check(o);
}

const ConformanceReport& ConformanceMonitor::finish() {
  Impl& s = *impl_;
  if (!s.finished) {
    s.stop();
    s.finished = true;
    for (std::size_t shape = 0; shape < s.offered.size(); ++shape) {
      for (const std::uint64_t packed : s.offered[shape]) {
        const model::Label label = model::Label::unpack(packed);
        const model::AbstractModel& m = *s.models[shape];
        s.report.offered.insert(
            conformance_rule_name(label, model::taken_by_free_robot(label) ? &m.free_robot(label.actor) : nullptr));
      }
    }
  }
  return s.report;
}

const ConformanceReport& ConformanceMonitor::report() const { return impl_->report; }

}  // namespace morphcheck::sim
