// The conformance monitor: one assembly phase at a time (from the seed's
// choice to the model's complete state, or the order to disassemble), the
// abstract model of the cycle's shape (the capped model of any K: physics
// has far more free robots than a concrete K holds), the set of its states
// consistent with what was seen, and the search for each observed change.

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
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
  std::vector<Observation> passed;         // every change since `explained` the model did not explain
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
    passed.clear();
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
  bool round_trip(const Observation& o) const;
  int gave_up_since_explained(const Observation& o) const;
  std::vector<int> newly_docking(const Observation& o) const;
  /// MORPHCHECK_CONFORMANCE_DEBUG: every observed change and the model path that explains it, on stderr.
  void debug(const Observation& o, const conformance::SearchResult& r) const {
    std::vector<BodyId> robots;
    std::string path;
    for (const auto& [label, actor] : r.witness) path += (path.empty() ? "" : ", ") + conformance_rule_name(label, actor);
    fmt::print(stderr, "{:.1f} {}\n      {}\n", x.world().time_s(), conformance::describe_changes(model(), current_before, o, robots),
               r.matched.empty() ? "(not explained)" : path);
  }
  Observation current_before;            // debug: the observation before the change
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
  if (std::getenv("MORPHCHECK_CONFORMANCE_DEBUG") != nullptr) debug(o, r);
  if (!r.limitation.empty()) incomplete(r.limitation);
  if (!r.matched.empty() && round_trip(o)) {
    // The path to `o` does not take the robot round: the changes it made meanwhile are unexplained.
    record_missing();
    if (!resync(o)) stop();
    return;
  }
  if (!r.matched.empty()) {
    report.explained += 1 + static_cast<std::uint64_t>(skipped);
    // Under `stall` the model may explain the controller's stuck-docking give-up by a stall as
    // well as by its give-up rule; a stall that was the give-up is named so, to tell the two apart.
    int give_ups = gave_up_since_explained(o);
    for (const auto& [label, actor] : r.witness) {
      std::string rule = conformance_rule_name(label, actor);
      if (rule == "stall:Docking" && give_ups > 0) {
        rule += ":give-up";
        --give_ups;
      }
      ++report.taken[rule];
    }
    beliefs = r.matched;
    explorer.reset();
    if (beliefs.size() > static_cast<std::size_t>(options.max_beliefs)) {
      beliefs.resize(static_cast<std::size_t>(options.max_beliefs));
      incomplete(fmt::format("more than {} model states consistent with the run; some were dropped", options.max_beliefs));
    }
    explained = o;
    unexplained.reset();
    passed.clear();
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
  passed.push_back(o);
  // The model's atomic exchanges (a grant, a lock and its news) take physics
  // a few periods: a change may be explained together with the next ones.
  if (++skipped <= options.max_skipped && o.problem.empty()) return;
  record_missing();
  if (!resync(o)) stop();
}

// A robot whose record left the one last explained, in changes the model did
// not explain, and came back to it (a give-up, a recovery and a new approach
// to the same face): a model path to the last observation need not take it
// round (it may just sit there), so it explains none of that. The atomic
// exchanges the skipping is for (a grant, a lock and its news) go forward.
bool ConformanceMonitor::Impl::round_trip(const Observation& o) const {
  auto key_of = [](const Observation& ob, BodyId b) -> std::optional<conformance::FreeKey> {
    for (const conformance::FreeView& v : ob.free) {
      if (v.body == b) return v.key;
    }
    return std::nullopt;  // in the organism
  };
  for (const conformance::FreeView& v : o.free) {
    if (key_of(explained, v.body) != v.key) continue;
    for (const Observation& p : passed) {
      if (key_of(p, v.body) != v.key) return true;
    }
  }
  return false;
}

// How many stuck-docking give-ups the robots made since the last explained observation.
int ConformanceMonitor::Impl::gave_up_since_explained(const Observation& o) const {
  int n = 0;
  for (const conformance::FreeView& v : o.free) {
    const auto was = std::find_if(explained.free.begin(), explained.free.end(),
                                  [&](const conformance::FreeView& e) { return e.body == v.body; });
    if (was != explained.free.end()) n += v.gave_up - was->gave_up;
  }
  return n;
}

// The sites at which a robot is docking now and was not when the model last
// explained the run: each sent MSG-DockingReady on entering Docking.
std::vector<int> ConformanceMonitor::Impl::newly_docking(const Observation& o) const {
  std::vector<int> out;
  for (const conformance::FreeView& v : o.free) {
    if (static_cast<model::SwarmState>(v.key & 7) != model::SwarmState::Docking || (v.key & 32) != 0) continue;
    const auto was = std::find_if(explained.free.begin(), explained.free.end(),
                                  [&](const conformance::FreeView& e) { return e.body == v.body; });
    if (was == explained.free.end() || was->key != v.key) out.push_back((v.key >> 7) - 1);
  }
  return out;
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
      const std::vector<int> ready = newly_docking(o);
      for (std::size_t s = 0; s < o.sites.size(); ++s) {
        model::SiteState st = m.site(d, static_cast<int>(s));
        const std::uint8_t key = o.sites[s];
        const bool sent = std::find(ready.begin(), ready.end(), static_cast<int>(s)) != ready.end();
        if (conformance::site_key(st) == key && !sent) continue;
        if (conformance::site_key(st) != key) {
          st.face = {static_cast<model::FaceStatus>(key & 7), (key & 8) != 0};
          st.child = static_cast<model::ChildPhase>(key >> 4);
          st.in_range_pending = st.ready_pending = false;
        }
        // Its MSG-DockingReady is in flight: the step it was sent in is the one the model lacked.
        if (sent && st.face.status != model::FaceStatus::Filled) st.ready_pending = true;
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
  passed.clear();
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
  s.current_before = s.current;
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
