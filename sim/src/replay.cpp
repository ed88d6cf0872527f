// The replay engine: the trace's scene on Box2D, the real controller on
// every robot, and a scheduler that steers the concrete run along the
// abstract one only within physics and the controller. It never makes a
// protocol step itself: it places bodies, switches free robots on when the
// trace's steps before theirs have happened (once on, a robot runs every
// period), arms the trace's faults, and holds a delivery no longer than the
// IR channel's latency. It watches the core's steps through
// ProtocolController::Shared::on_event and matches them, robot by robot,
// against the trace's inputs; the property is judged by the physical
// monitors (replay_monitors.cpp), never by the trace.
#include "morphcheck/sim/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "morphcheck/model/robot.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/protocol_controller.hpp"
#include "morphcheck/sim/world.hpp"
#include "replay_faults.hpp"
#include "replay_internal.hpp"

namespace morphcheck::sim {

const char* to_string(ReplayOutcome o) {
  switch (o) {
    case ReplayOutcome::reproduced: return "reproduced";
    case ReplayOutcome::not_reproduced: return "not reproduced";
    case ReplayOutcome::error: return "error";
  }
  return "?";
}

namespace {

using namespace replay_detail;

/// A robot the scheduler switches on when the trace wants it: until then
/// its controller is not called (a robot not yet put into the arena, as a
/// body in its place). Once on, it runs every period: it is never frozen.
class SteeredController final : public RobotController {
 public:
  explicit SteeredController(const ProtocolController::Shared* shared)
      : inner_(std::make_unique<ProtocolController>(shared)) {}
  ControlOutput control(const ControlInput& in) override {
    if (!on) {
      ControlOutput out;
      out.state = state_;
      return out;
    }
    ControlOutput out = inner_->control(in);
    state_ = out.state;
    return out;
  }
  ProtocolController& inner() { return *inner_; }
  bool on = false;

 private:
  std::unique_ptr<ProtocolController> inner_;
  std::string state_ = "Flocking";
};

struct Seen {
  BodyId body = kNoBody;
  std::string event;
  std::string face;
  std::string before;
  std::string after;
};

struct Expect {
  int step = 0;
  int round = 0;
  const ReplayInput* input = nullptr;
};

// The controller knows a face's grantee (and a parent its child) only from
// who spoke, the abstract model from its state: the first MSG-InRange of a
// hardened grantee is `:from-grantee` in the model and not in Box2D. Both
// are the same core event otherwise.
std::string base_event(const std::string& e) {
  for (const char* suffix : {":from-grantee", ":from-child"}) {
    const std::string x = suffix;
    if (e.size() > x.size() && e.compare(e.size() - x.size(), x.size(), x) == 0) return e.substr(0, e.size() - x.size());
  }
  return e;
}
bool same_event(const std::string& a, const std::string& b) { return base_event(a) == base_event(b); }

// The core event that hears a one-shot IR message an organism robot receives.
const char* receipt_of(model::Message kind) {
  switch (kind) {
    case model::Message::InRange: return "heard-in-range";
    case model::Message::DockingReady: return "heard-docking-ready";
    case model::Message::Release: return "heard-release";
    default: return nullptr;
  }
}

bool is_free_name(const ReplayScenario& sc, const std::string& name) {
  return name.size() >= 2 && name[0] == 'f' && !sc.tree.find_by_name(name) &&
         std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

class Replayer {
 public:
  Replayer(const ReplayScenario& sc, const ReplayOptions& opt, const ReplayPlacement& placement,
           const ReplayControl& control)
      : sc_(sc),
        opt_(opt),
        placement_(placement),
        control_(control),
        world_(opt.def, opt.seed),
        geo_(sc.tree, opt.def.robot_side_m),
        monitor_(sc.property, geo_, opt.def.control_period_s) {
    res_.property = sc.property;
    res_.placement = placement;
  }

  ReplayResult run() {
    if (!build()) return finish();
    if (opt_.animation != nullptr) opt_.animation->capture(world_);
    last_match_s_ = last_progress_s_ = 0.0;
    switch_on();
    while (!finished_) {
      if (world_.time_s() >= opt_.time_limit_s) {
        error(fmt::format("the simulated time limit of {:.0f} s was reached with neither outcome", opt_.time_limit_s));
        break;
      }
      faults_.set_step(world_.steps());
      world_.step();
      if (opt_.animation != nullptr) opt_.animation->capture(world_);
      refresh_names();
      // Before the bus moves this step's messages on: a step that loses one arms its drop here.
      process_seen();
      bus_.advance();
      if (finished_) break;
      environment_steps();
      switch_on();
      check_outcome();
    }
    return finish();
  }

 private:
  // --- building the scene -------------------------------------------------
  bool build() {
    const std::size_t n = sc_.tree.size();
    if (!sc_.socket) return error("the replay needs the power socket north of the seed (the trace has --no-socket)");
    if (sc_.initial_organism.size() != 1 || sc_.tree.find_by_name(sc_.initial_organism[0]) != organisms::Tree::root()) {
      return error("the replay starts from the seed alone; this trace starts with " +
                   std::to_string(sc_.initial_organism.size()) + " organism robots");
    }
    if (!geo_.layout().embeddable()) return error("the shape does not fit on the grid");
    model::FaceTimerSteps timers;
    timers.inrange_silence = opt_.def.inrange_silence_steps;
    shared_.knowledge = model::Knowledge::of(sc_.protocol, std::vector<organisms::Tree>{sc_.tree}, timers);
    shared_.bus = &bus_;
    // As `simulate` runs it, unless this attempt names the give-up off.
    shared_.docking_give_up_steps = control_.docking_give_up ? -1 : 0;
    shared_.on_event = [this](BodyId b, const model::RobotEvent& e, const model::RobotOutput& o) {
      if (!o.handled || b >= steered_.size() || steered_[b] == nullptr) return;
      const model::EventWords w = model::words_of(e);
      const std::string after = steered_[b]->inner().robot().describe();
      seen_.push_back({b, w.name, w.face, describe_[b], after});
      describe_[b] = after;
    };

    const BodyId socket = world_.add_socket(geo_.socket_pose());
    world_.set_socket_beacons(0);
    shared_.socket = socket;
    const BodyId seed = add_robot(geo_.node_pose(organisms::Tree::root()));
    if (!world_.weld(socket, Face::right, seed)) return error("could not lock the seed onto the socket");
    shared_.socket_taken = true;
    shared_.seed = seed;
    steered_[seed]->inner().start_as_seed();
    name_body(sc_.tree.display_name(organisms::Tree::root()), seed);
    seed_ = seed;

    // Free robots, in the order the trace names them, each in front of the
    // site it goes for; then as many more as keep K roaming at the end.
    std::vector<std::string> free_names;
    auto note = [&](const std::string& name) {
      if (is_free_name(sc_, name) && std::find(free_names.begin(), free_names.end(), name) == free_names.end()) {
        free_names.push_back(name);
      }
    };
    std::set<std::string> docked_at_end{sc_.initial_organism.begin(), sc_.initial_organism.end()};
    for (const ReplayStep& s : sc_.steps) {
      note(s.robot);
      for (const ReplayInput& in : s.inputs) note(in.robot);
      for (const ReplayMessage& m : s.messages) {
        note(m.sender);
        note(m.receiver);
      }
      if (!s.becomes.empty()) docked_at_end.insert(s.becomes);
    }
    int roaming_named = 0;
    for (const std::string& f : free_names) {
      if (!becomes_of(f)) ++roaming_named;
    }
    for (int i = roaming_named; i < sc_.free_robots; ++i) {
      free_names.push_back(fmt::format("f{}", free_names.size() + 1));
    }
    // The site nobody has taken at the end: the first node (pre-order) not
    // docked whose parent is.
    std::optional<ReplaySite> open_at_end;
    for (organisms::NodeId v = 1; v < n && !open_at_end; ++v) {
      const organisms::Node& node = sc_.tree.node(v);
      if (!docked_at_end.count(sc_.tree.display_name(v)) && docked_at_end.count(sc_.tree.display_name(node.parent))) {
        open_at_end = ReplaySite{sc_.tree.display_name(node.parent), node.side_in_parent};
      }
    }
    std::map<std::pair<std::string, int>, int> at_site;
    std::vector<Pose> placed;
    for (const std::string& f : free_names) {
      std::optional<ReplaySite> site;
      for (const ReplayStep& s : sc_.steps) {
        if (s.robot == f && s.site) {
          site = s.site;
          break;
        }
      }
      if (!site) {
        if (const auto node = becomes_of(f)) {
          const organisms::NodeId v = *sc_.tree.find_by_name(*node);
          site = ReplaySite{sc_.tree.display_name(sc_.tree.node(v).parent), sc_.tree.node(v).side_in_parent};
        } else if (open_at_end) {
          site = open_at_end;
        } else {
          site = ReplaySite{sc_.tree.display_name(organisms::Tree::root()), organisms::Side::Back};
        }
      }
      const auto rec = sc_.tree.find_by_name(site->recruiter);
      if (!rec) return error("the trace names a site of robot " + site->recruiter + ", which the shape does not have");
      int& k = at_site[{site->recruiter, static_cast<int>(site->side)}];
      const Pose p = free_robot_start(geo_, *rec, site->side, k++, placed, placement_);
      placed.push_back(p);
      const BodyId b = add_robot(p);
      site_of_[f] = *site;
      name_body(f, b);
      if (const auto node = becomes_of(f)) name_body(*node, b);
    }
    bus_.resize(world_.body_count());
    bus_.set_drop([this](BodyId to, const BusMessage& m) { return drop_bus(to, m); });
    faults_.set_hold([this](const IrMessage& m, BodyId receiver) { return hold_delivery(m, receiver); });
    if (sc_.faults.crosstalk) {
      faults_.set_crosstalk([this](const IrMessage& m, BodyId receiver, FaceMask channels) {
        return crosstalk_channels(m, receiver, channels);
      });
    }
    world_.set_fault_injector(&faults_);

    // What each robot must do, in the trace's order.
    for (const ReplayStep& s : sc_.steps) {
      for (const ReplayInput& in : s.inputs) {
        if (!body_of_.count(in.robot)) return error("the trace names robot " + in.robot + ", which the replay cannot place");
      }
    }
    find_loss_origins();
    step_done_.assign(sc_.steps.size(), false);
    remaining_.assign(sc_.steps.size(), 0);
    enqueue(0, 0);
    for (const auto& [name, body] : body_of_) res_.robots.emplace_back(name, body);
    deadlock_after_s_ = deadlock_window_s(opt_.def, sc_.protocol, timers, control_.docking_give_up);
    max_hold_steps_ = ir_latency_steps(opt_.def);
    res_.deadlock_window_s = deadlock_after_s_;
    res_.max_hold_s = max_hold_steps_ * opt_.def.control_period_s;
    return true;
  }

  std::optional<std::string> becomes_of(const std::string& free_name) const {
    for (const ReplayStep& s : sc_.steps) {
      if (s.robot == free_name && !s.becomes.empty()) return s.becomes;
    }
    return std::nullopt;
  }

  BodyId add_robot(const Pose& p) {
    auto c = std::make_unique<SteeredController>(&shared_);
    SteeredController* raw = c.get();
    const BodyId b = world_.add_robot(p, std::move(c));
    if (steered_.size() <= b) {
      steered_.resize(b + 1, nullptr);
      describe_.resize(b + 1);
      names_of_.resize(b + 1);
    }
    steered_[b] = raw;
    describe_[b] = raw->inner().robot().describe();
    return b;
  }

  void name_body(const std::string& name, BodyId b) {
    body_of_[name] = b;
    names_of_[b].push_back(name);
  }

  // The inputs of steps [from, end) for this round, onto each robot's queue.
  void enqueue(int from, int round) {
    for (std::size_t i = static_cast<std::size_t>(from); i < sc_.steps.size(); ++i) {
      step_done_[i] = false;
      remaining_[i] = static_cast<int>(sc_.steps[i].inputs.size());
      for (const ReplayInput& in : sc_.steps[i].inputs) {
        queue_[in.robot].push_back(expects_.size());
        expects_.push_back({static_cast<int>(i), round, &in});
      }
    }
    first_undone_ = static_cast<std::size_t>(from);
    round_ = round;
  }

  void refresh_names() {
    views_.clear();
    for (BodyId b = 0; b < steered_.size(); ++b) {
      if (steered_[b] == nullptr) continue;
      const ProtocolController& c = steered_[b]->inner();
      // Organism robots go by their node name once they have one.
      std::string name = names_of_[b].front();
      if (c.robot().in_organism() && names_of_[b].size() > 1) name = names_of_[b].back();
      views_.push_back({name, b, &c});
    }
  }

  // A message the trace has in flight: an organism robot hears MSG-InRange,
  // MSG-DockingReady or MSG-Release when its next step in the trace is that
  // receipt (from that sender) and every earlier step has happened, but the
  // channel holds a delivery no longer than IR's own latency
  // (ir_latency_steps): what the trace keeps in flight longer, physics
  // does not.
  bool hold_delivery(const IrMessage& m, BodyId receiver) {
    const auto key = std::make_tuple(m.sender, m.kind, static_cast<int>(m.face), receiver);
    if (!wants_hold(m, receiver)) {
      held_since_.erase(key);
      return false;
    }
    const auto [it, fresh] = held_since_.try_emplace(key, world_.steps());
    if (world_.steps() - it->second >= static_cast<std::uint64_t>(max_hold_steps_)) {
      held_since_.erase(it);
      return false;
    }
    return true;
  }

  bool wants_hold(const IrMessage& m, BodyId receiver) const {
    if (trace_done() || receiver >= steered_.size() || steered_[receiver] == nullptr) return false;
    if (!steered_[receiver]->inner().robot().in_organism()) return false;
    const auto kind = static_cast<model::Message>(m.kind);
    const char* receipt = receipt_of(kind);
    if (receipt == nullptr) return false;
    for (const std::string& name : names_of_[receiver]) {
      auto it = queue_.find(name);
      if (it == queue_.end() || it->second.empty()) continue;
      const Expect& e = expects_[it->second.front()];
      if (e.input->event.rfind(receipt, 0) != 0) continue;
      // ... and every step the trace puts before it has happened.
      if (static_cast<std::size_t>(e.step) != first_undone_) continue;
      // The receipt is next: deliver it if the step names this sender, or no sender it can place.
      const ReplayStep& st = sc_.steps[static_cast<std::size_t>(e.step)];
      bool named_other = false;
      for (const ReplayMessage& msg : st.messages) {
        if (msg.kind != kind || !msg.delivered) continue;
        const auto sb = body_of_.find(msg.sender);
        if (sb == body_of_.end() || sb->second == m.sender) return false;
        named_other = true;
      }
      if (!named_other) return false;
    }
    return true;
  }

  // Bus-loss: the first message of that kind from that sender (to that
  // receiver, when the trace names one) after the step is lost.
  bool drop_bus(BodyId to, const BusMessage& m) {
    const model::Message kind = m.kind == BusMessage::Kind::NewRobotAttached ? model::Message::NewRobotAttached
                                : m.kind == BusMessage::Kind::OrganismInfo   ? model::Message::OrganismInfo
                                                                             : model::Message::None;
    for (BusDrop& d : bus_drops_) {
      if (d.struck || d.kind != kind || d.sender != m.from || (d.receiver != kNoBody && d.receiver != to)) continue;
      d.struck = true;
      losses_[d.loss].second.struck = true;
      losses_[d.loss].second.time_s = world_.time_s();
      return true;
    }
    return false;
  }

  // Crosstalk (model.md §3): a message meant for one face of a recruiter
  // heard on a neighbouring face too. When the receiver's next step in the
  // trace is that message's receipt on a face whose channel did not hear it,
  // the channel adds that face.
  FaceMask crosstalk_channels(const IrMessage& m, BodyId receiver, FaceMask channels) const {
    if (trace_done() || receiver >= steered_.size() || steered_[receiver] == nullptr) return 0;
    const auto kind = static_cast<model::Message>(m.kind);
    const char* receipt = receipt_of(kind);
    if (receipt == nullptr) return 0;
    FaceMask extra = 0;
    for (const std::string& name : names_of_[receiver]) {
      auto it = queue_.find(name);
      if (it == queue_.end() || it->second.empty()) continue;
      const ReplayInput& in = *expects_[it->second.front()].input;
      if (in.event.rfind(receipt, 0) != 0) continue;
      for (organisms::Side s : organisms::kAllSides) {
        const Face f = face_of(s);
        if (organisms::side_name(s) != in.face || has(channels, f)) continue;
        // Only onto a neighbouring channel of one that heard it.
        const auto left = static_cast<Face>((index(f) + 1) % 4), right = static_cast<Face>((index(f) + 3) % 4);
        if (has(channels, left) || has(channels, right)) extra = static_cast<FaceMask>(extra | bit(f));
      }
    }
    return extra;
  }

  // --- following the trace ------------------------------------------------
  void process_seen() {
    std::vector<Seen> seen = std::move(seen_);
    seen_.clear();
    const double now = world_.time_s();
    for (const Seen& s : seen) {
      if (s.event == "become-seed") continue;  // the scene's set-up, not a trace step
      if (std::getenv("MORPHCHECK_REPLAY_DEBUG") != nullptr) {
        fmt::print(stderr, "{:.1f} body {} {} {} : {} -> {}\n", now, s.body, s.event, s.face, s.before, s.after);
      }
      const bool changed = s.before != s.after;
      if (changed) last_progress_s_ = now;
      std::optional<std::size_t> best;
      for (const std::string& name : names_of_[s.body]) {
        auto it = queue_.find(name);
        if (it == queue_.end() || it->second.empty()) continue;
        const std::size_t idx = it->second.front();
        if (!best || expects_[idx].step < expects_[*best].step) best = idx;
      }
      if (best && same_event(expects_[*best].input->event, s.event) && expects_[*best].input->face == s.face) {
        consume(*best);
        continue;
      }
      if (!changed) {
        // A self-loop the trace leaves out (a repeated MSG-InRange restarting T, say); a receipt is remembered.
        if (s.event.rfind("heard-", 0) == 0) last_receipt_[s.body] = {s.event, now};
        continue;
      }
      // After the trace, a safety property's run goes on: the monitor judges it.
      if (trace_done() && (open_ended() || monitor_.safety())) continue;
      const std::string observed = s.face.empty() ? s.event : s.event + " on its " + s.face + " face";
      if (unheard_in_trace(s)) {
        res_.extra_steps.push_back(fmt::format("{:.1f} s: {} took {}, a message the trace sends it and leaves in "
                                               "flight (IR delivers it within {:.1f} s)",
                                               now, names_of_[s.body].back(), observed, res_.max_hold_s));
        continue;
      }
      if (!best && monitor_.safety()) {
        // A robot the trace is done with goes on (a later step of the model's
        // that the trace, a prefix, leaves out): the others follow the trace.
        res_.extra_steps.push_back(fmt::format("{:.1f} s: {} took {} after its last step in the trace", now,
                                               names_of_[s.body].back(), observed));
        continue;
      }
      if (s.event.rfind("heard-", 0) == 0) last_receipt_[s.body] = {s.event, now};
      if (best) {
        diverge(expects_[*best].step, *expects_[*best].input, s.body, observed);
      } else if (!trace_done()) {
        // A robot done with the trace moved while others still had steps.
        const ReplayStep& st = sc_.steps[first_undone_];
        diverge(static_cast<int>(first_undone_), first_input(st), s.body, observed);
      } else {
        after_the_end(s.body, observed);
      }
      return;
    }
  }

  // The receipt of a message the trace sent this robot in a step already
  // followed and never has it receive: the abstract channel keeps it in
  // flight, IR delivers it within its latency. Another run of the model
  // (the receipt is one of its steps there); the replay goes on along the
  // trace, the property judged by the monitors, and notes it.
  bool unheard_in_trace(const Seen& s) const {
    std::optional<model::Message> kind;
    for (const model::Message m : {model::Message::InRange, model::Message::DockingReady, model::Message::Release}) {
      if (s.event.rfind(receipt_of(m), 0) == 0) kind = m;
    }
    if (!kind) return false;
    for (const std::string& name : names_of_[s.body]) {
      const auto it = queue_.find(name);
      if (it == queue_.end()) continue;
      for (const std::size_t idx : it->second) {
        if (expects_[idx].input->event.rfind(receipt_of(*kind), 0) == 0) return false;  // the trace's receipt is still to come
      }
    }
    for (std::size_t i = 0; i < first_undone_ && i < sc_.steps.size(); ++i) {
      for (const ReplayMessage& m : sc_.steps[i].messages) {
        if (m.kind != *kind || !m.delivered) continue;
        for (const std::string& name : names_of_[s.body]) {
          if (m.receiver == name) return true;
        }
      }
    }
    return false;
  }

  void consume(std::size_t idx) {
    const Expect& e = expects_[idx];
    queue_[e.input->robot].pop_front();
    last_match_s_ = world_.time_s();
    arm_losses(e.step, e.input->robot);
    if (--remaining_[static_cast<std::size_t>(e.step)] == 0) complete(static_cast<std::size_t>(e.step));
  }

  void complete(std::size_t i) {
    step_done_[i] = true;
    res_.marks.push_back({static_cast<int>(i), world_.time_s(), round_});
    if (round_ == 0) ++res_.steps_followed;
    while (first_undone_ < sc_.steps.size() && step_done_[first_undone_]) ++first_undone_;
    if (trace_done()) done_at_s_ = world_.time_s();
  }

  bool trace_done() const { return first_undone_ >= sc_.steps.size(); }
  // Liveness without a cycle: after the trace, the run may go on; what counts is whether the shape finishes.
  bool open_ended() const {
    return !sc_.loop_start && (sc_.property == "always-assemblable" || sc_.property == "eventually-assembled");
  }

  static const ReplayInput& first_input(const ReplayStep& st) {
    static const ReplayInput none;
    return st.inputs.empty() ? none : st.inputs.front();
  }

  // The messages a step loses, once the sender has taken its part in it
  // (or, for a sender with no input there, once the step is next).
  // A loss in a step of its own (an environment step: "organism info lost
  // on the bus") strikes a message sent earlier and still in flight: its
  // drop is armed at the step that sent it, the latest earlier step with a
  // message of that kind from that sender.
  void find_loss_origins() {
    for (std::size_t k = 0; k < sc_.steps.size(); ++k) {
      const ReplayStep& st = sc_.steps[k];
      for (std::size_t m = 0; m < st.messages.size(); ++m) {
        const ReplayMessage& msg = st.messages[m];
        if (msg.delivered) continue;
        int origin = static_cast<int>(k);
        if (st.inputs.empty()) {
          for (int j = static_cast<int>(k) - 1; j >= 0; --j) {
            const auto& earlier = sc_.steps[static_cast<std::size_t>(j)].messages;
            if (std::any_of(earlier.begin(), earlier.end(), [&](const ReplayMessage& e) {
                  return e.delivered && e.kind == msg.kind && e.sender == msg.sender;
                })) {
              origin = j;
              break;
            }
          }
        }
        loss_origins_.push_back({origin, static_cast<int>(k), static_cast<int>(m)});
      }
    }
  }

  void arm_losses(int origin, const std::string& by) {
    for (const auto& [from, step, m] : loss_origins_) {
      if (from != origin) continue;
      if (by.empty()) {
        // Once the step is next: only for a sender that takes no part in it (it arms on its own input otherwise).
        const ReplayStep& o = sc_.steps[static_cast<std::size_t>(origin)];
        const std::string& sender = sc_.steps[static_cast<std::size_t>(step)].messages[static_cast<std::size_t>(m)].sender;
        if (std::any_of(o.inputs.begin(), o.inputs.end(), [&](const ReplayInput& in) { return in.robot == sender; })) continue;
      }
      arm_loss(step, static_cast<std::size_t>(m), by);
    }
  }

  void arm_loss(int step, std::size_t m, const std::string& by) {
    const ReplayStep& st = sc_.steps[static_cast<std::size_t>(step)];
    {
      const ReplayMessage& msg = st.messages[m];
      const std::string sender = body_of_.count(msg.sender) ? msg.sender : st.robot;
      if (!by.empty() && sender != by) return;
      if (!armed_.insert({round_, step, static_cast<int>(m)}).second) return;
      const auto sb = body_of_.find(sender);
      if (sb == body_of_.end()) return;
      const auto rb = body_of_.find(msg.receiver);
      if (model::is_bus_message(msg.kind)) {
        bus_drops_.push_back({sb->second, msg.kind, rb == body_of_.end() ? kNoBody : rb->second, false,
                              losses_.size()});
        losses_.push_back({kNoRule, ReplayLoss{step, msg.kind, sender, rb == body_of_.end() ? "" : msg.receiver,
                                               world_.time_s(), false}});
        return;
      }
      const std::size_t rule =
          faults_.arm_drop(sb->second, kind_of(msg.kind), rb == body_of_.end() ? kNoBody : rb->second);
      losses_.push_back({rule, ReplayLoss{step, msg.kind, sender, rb == body_of_.end() ? "" : msg.receiver,
                                          world_.time_s(), false}});
    }
  }

  // Steps with no core event (a loss, a death) happen when they are next.
  void environment_steps() {
    while (!trace_done()) {
      const ReplayStep& st = sc_.steps[first_undone_];
      arm_losses(static_cast<int>(first_undone_), "");
      if (!st.inputs.empty()) break;
      if (st.text.find(" dies") != std::string::npos || st.text.find(" died") != std::string::npos) {
        if (const auto it = body_of_.find(st.robot); it != body_of_.end()) faults_.kill(it->second);
      }
      last_match_s_ = world_.time_s();
      complete(first_undone_);
    }
    // A lock the trace lets fail, and a stall it injects, when that robot's
    // own next input is that (the lock and the wheels are the robot's own:
    // IR brings the trace's other steps about sooner than the trace's order).
    for (auto& [name, q] : queue_) {
      if (q.empty()) continue;
      const Expect& e = expects_[q.front()];
      const BodyId b = body_of_.at(name);
      if (e.input->event == "lock-failed" && sc_.faults.dock_fail && !lock_failure_armed_.count(q.front())) {
        lock_failure_armed_.insert(q.front());
        for (organisms::Side s : organisms::kAllSides) {
          if (organisms::side_name(s) == e.input->face) faults_.arm_lock_failure(b, face_of(s));
        }
      }
      // The model's give-up is the controller's own timer: it runs out by itself.
      const bool give_up = sc_.steps[static_cast<std::size_t>(e.step)].give_up;
      faults_.set_stalled(b, e.input->event == "stalled" && !give_up && (sc_.faults.stall || knock_out(q.front(), name, b)));
    }
  }

  // The trace's `jostle` fault: a competitor knocks the robot in Docking
  // out of the docking position. The replay injects it as a stall of that
  // robot, named in the outcome (the physics did not push it).
  bool knock_out(std::size_t expect, const std::string& name, BodyId b) {
    if (!sc_.jostle_fault || expects_[expect].input->event != "stalled") return false;
    if (steered_[b]->inner().robot().swarm().state != model::SwarmState::Docking) return false;
    if (knocked_.insert(expect).second) {
      res_.settings.push_back(fmt::format("fault injected: jostle, {} knocked out of the docking position as a stall "
                                          "(step {})",
                                          name, expects_[expect].step));
    }
    return true;
  }

  // Free robots are switched on when the trace step `lead_steps` before
  // their first is next (a robot with no step, when the trace is done),
  // and never off again: a waiting robot keeps sensing.
  void switch_on() {
    for (BodyId b = 0; b < steered_.size(); ++b) {
      if (steered_[b] == nullptr || steered_[b]->on) continue;
      if (b == seed_) {
        steered_[b]->on = true;
        continue;
      }
      std::optional<int> first;
      for (const std::string& name : names_of_[b]) {
        for (std::size_t i = 0; i < sc_.steps.size() && !first; ++i) {
          const auto& ins = sc_.steps[i].inputs;
          if (std::any_of(ins.begin(), ins.end(), [&](const ReplayInput& in) { return in.robot == name; })) {
            first = static_cast<int>(i);
          }
        }
      }
      steered_[b]->on = first ? static_cast<int>(first_undone_) + placement_.lead_steps >= *first : trace_done();
    }
  }

  // --- outcomes -----------------------------------------------------------
  bool shape_finished() const {
    int docked = 0;
    for (const RobotView& v : views_) {
      if (!v.in_organism()) continue;
      ++docked;
      if (!v.controller->robot().organism().informed) return false;
    }
    return docked >= static_cast<int>(sc_.tree.size());
  }

  // The faces still recruiting (beacon lit), and who is where they wait.
  std::string waiting_sites() const {
    std::vector<std::string> sites;
    for (const RobotView& v : views_) {
      if (!v.in_organism()) continue;
      for (Face f : {Face::back, Face::left, Face::right}) {
        if (!has(world_.beacons(v.body), f)) continue;
        std::string at;
        for (const RobotView& r : views_) {
          if (!r.in_organism() && world_.alignment(r.body, v.body, f).within_capture) at = ", " + r.name + " at its docking position";
        }
        sites.push_back(fmt::format("robot {}'s {} face recruiting{}", v.name, face_name(f), at));
      }
    }
    if (sites.empty()) return "no face recruiting";
    std::string out;
    for (const std::string& x : sites) out += (out.empty() ? "" : "; ") + x;
    return out;
  }

  int docked() const {
    return static_cast<int>(std::count_if(views_.begin(), views_.end(), [](const RobotView& v) { return v.in_organism(); }));
  }

  void check_outcome() {
    const double now = world_.time_s();
    if (monitor_.safety()) {
      if (const auto v = monitor_.check(world_, views_)) return reproduce(*v);
    }
    if (!trace_done()) {
      if (now - last_match_s_ > opt_.step_timeout_s) {
        const ReplayStep& st = sc_.steps[first_undone_];
        // The input still missing in that step.
        const ReplayInput* missing = &first_input(st);
        for (const auto& [name, q] : queue_) {
          if (!q.empty() && static_cast<std::size_t>(expects_[q.front()].step) == first_undone_) missing = expects_[q.front()].input;
        }
        const auto b = body_of_.find(missing->robot);
        diverge(static_cast<int>(first_undone_), *missing, b == body_of_.end() ? kNoBody : b->second, "");
      }
      return;
    }
    if (sc_.loop_start) {
      if (round_ >= opt_.loop_rounds) {
        res_.rounds = round_;
        return reproduce(fmt::format("the lasso's cycle (steps {} to {}) seen again {} times: a livelock",
                                     *sc_.loop_start, sc_.steps.size() - 1, round_));
      }
      res_.rounds = round_;
      enqueue(*sc_.loop_start, round_ + 1);
      return;
    }
    const bool liveness = open_ended() || sc_.property == "no-deadlock";
    if (liveness) {
      if (shape_finished()) {
        return not_reproduced(static_cast<int>(sc_.steps.size()), "the shape is finished",
                              fmt::format("the organism finished the shape at {:.1f} s", now), "none identified");
      }
      if (now - last_progress_s_ > deadlock_after_s_) {
        return reproduce(fmt::format("deadlock: no protocol progress since {:.1f} s (longer than every timer, {:.0f} s), "
                                     "{} of {} robots docked, the shape unfinished; {}",
                                     last_progress_s_, deadlock_after_s_, docked(), sc_.tree.size(), waiting_sites()));
      }
      if (open_ended() && now - done_at_s_ > 10 * opt_.settle_s) {
        return reproduce(fmt::format("the shape still unfinished {:.0f} s after the trace's last step ({} of {} robots docked)",
                                     now - done_at_s_, docked(), sc_.tree.size()));
      }
      return;
    }
    if (now - done_at_s_ > opt_.settle_s) {
      const int last = static_cast<int>(sc_.steps.size()) - 1;
      const ReplayStep& st = sc_.steps.back();
      const auto b = body_of_.find(first_input(st).robot.empty() ? st.robot : first_input(st).robot);
      const Explanation x = explain(world_, geo_, sc_, views_, st, first_input(st),
                                    b == body_of_.end() ? kNoBody : b->second, "");
      not_reproduced(last, "step " + std::to_string(last) + ": " + st.text,
                     fmt::format("every step followed, but no {} within {:.0f} s: {}", sc_.property, opt_.settle_s,
                                 x.physics),
                     x.rule);
    }
  }

  void after_the_end(BodyId body, const std::string& observed) {
    const RobotView* v = nullptr;
    for (const RobotView& r : views_) {
      if (r.body == body) v = &r;
    }
    const std::string who = v != nullptr ? v->name : "?";
    std::string physics = fmt::format("{} took {} at {:.1f} s (now {})", who, observed, world_.time_s(),
                                      v != nullptr ? v->controller->robot().describe() : "?");
    std::string rule = "none identified";
    if (observed == "organism-info") {
      physics += ": the bus delivers it one period after the lock; the trace kept it in flight and then lost it";
      rule = rule::kBusInFlight;
    }
    // The trace's deadlock rests on a dead body blocking the site (docs/model-semantics.md, "The world": blocking).
    for (const RobotView& r : views_) {
      if (rule != "none identified" || r.in_organism() || !world_.dead(r.body) || r.body == body) continue;
      physics += fmt::format(", past {}, dead: a body that died aligning stands where it died, not in the approach "
                             "cell, and blocks the beacon and IR from some sides only",
                             r.name);
      rule = rule::kBlocking;
    }
    // A free robot that the model leaves without any event, at a closed site.
    if (const auto it = site_of_.find(who); it != site_of_.end() && v != nullptr && !v->in_organism()) {
      std::vector<std::string> docked_names;
      for (const RobotView& r : views_) {
        if (r.in_organism()) docked_names.push_back(r.name);
      }
      const auto rec = sc_.tree.find_by_name(it->second.recruiter);
      const std::string blocker = rec ? geo_.approach_blocker(*rec, it->second.side, docked_names) : "";
      if (!blocker.empty()) {
        physics += fmt::format(": robot {}'s {} face, whose approach cell is {}, still reaches it by IR round the "
                               "obstacle (the model offers a closed site's MSG-Recruitment to nobody)",
                               it->second.recruiter, organisms::side_name(it->second.side), blocker);
        rule = rule::kOpenSite;
      }
    }
    not_reproduced(static_cast<int>(sc_.steps.size()), "no step after the last (the trace ends there)", physics, rule);
  }

  void diverge(int step, const ReplayInput& expected, BodyId body, const std::string& observed) {
    ReplayStep st = sc_.steps[static_cast<std::size_t>(step)];
    // A free robot's step that names no site is about the site it went for.
    if (!st.site) {
      if (const auto it = site_of_.find(expected.robot); it != site_of_.end()) st.site = it->second;
    }
    Explanation x = explain(world_, geo_, sc_, views_, st, expected, body, observed);
    if (const auto early = early_receipt(body)) x = *early;
    std::string exp = fmt::format("step {}: {}", step, st.text);
    if (!expected.event.empty()) exp += fmt::format(" ({} {})", expected.robot, expected.event);
    not_reproduced(step, exp, fmt::format("at {:.1f} s: {}", world_.time_s(), x.physics), x.rule);
  }

  // The robot heard, before it diverged, a message the trace has it hear
  // only later: the trace keeps it in flight longer than IR does.
  std::optional<Explanation> early_receipt(BodyId body) const {
    const auto heard = last_receipt_.find(body);
    if (heard == last_receipt_.end() || body >= names_of_.size()) return std::nullopt;
    for (const std::string& name : names_of_[body]) {
      const auto q = queue_.find(name);
      if (q == queue_.end()) continue;
      for (const std::size_t idx : q->second) {
        const Expect& e = expects_[idx];
        if (!same_event(e.input->event, heard->second.first)) continue;
        return Explanation{fmt::format("{} took {} at {:.1f} s, which the trace has it take only at step {} (the trace "
                                       "keeps the message in flight; IR delivers it within {:.1f} s)",
                                       name, heard->second.first, heard->second.second, e.step, res_.max_hold_s),
                           rule::kInFlight};
      }
    }
    return std::nullopt;
  }

  void reproduce(const std::string& what) {
    res_.outcome = ReplayOutcome::reproduced;
    res_.failed_at_s = world_.time_s();
    res_.monitor = what;
    finished_ = true;
  }

  void not_reproduced(int step, const std::string& expected, const std::string& physics, const std::string& rule) {
    res_.outcome = ReplayOutcome::not_reproduced;
    res_.diverged_step = step;
    res_.diverged_at_s = world_.time_s();
    res_.expected = expected;
    res_.physics = physics;
    res_.world_rule = rule;
    finished_ = true;
  }

  bool error(const std::string& why) {
    res_.outcome = ReplayOutcome::error;
    res_.error = why;
    finished_ = true;
    return false;
  }

  ReplayResult finish() {
    res_.simulated_s = world_.time_s();
    res_.trajectory_hash = world_.trajectory_hash();
    res_.rounds = std::max(res_.rounds, round_);
    for (auto& [rule, loss] : losses_) {
      if (rule == kNoRule) {
        res_.losses.push_back(loss);
        continue;
      }
      loss.struck = faults_.struck(rule);
      if (loss.struck) loss.time_s = static_cast<double>(faults_.struck_step(rule)) * opt_.def.control_period_s;
      res_.losses.push_back(loss);
    }
    return res_;
  }

  const ReplayScenario& sc_;
  const ReplayOptions& opt_;
  ReplayPlacement placement_;
  ReplayControl control_;
  ReplayResult res_;
  World world_;
  SceneGeometry geo_;
  PropertyMonitor monitor_;
  Bus bus_;
  ProtocolController::Shared shared_;
  ReplayFaults faults_;
  BodyId seed_ = kNoBody;
  std::vector<SteeredController*> steered_;   // by body; nullptr for the socket
  std::vector<std::string> describe_;
  std::vector<std::vector<std::string>> names_of_;
  std::map<std::string, BodyId> body_of_;
  std::map<std::string, ReplaySite> site_of_;   // free robots: the site each was placed at
  std::vector<RobotView> views_;
  std::vector<Seen> seen_;
  std::vector<Expect> expects_;
  std::map<std::string, std::deque<std::size_t>> queue_;
  std::vector<bool> step_done_;
  std::vector<int> remaining_;
  std::size_t first_undone_ = 0;
  int round_ = 0;
  std::set<std::tuple<int, int, int>> armed_;
  std::vector<std::tuple<int, int, int>> loss_origins_;   // (arming step, losing step, message)
  std::set<std::size_t> lock_failure_armed_;
  static constexpr std::size_t kNoRule = static_cast<std::size_t>(-1);   // a bus loss: no channel rule
  std::vector<std::pair<std::size_t, ReplayLoss>> losses_;
  struct BusDrop {
    BodyId sender = kNoBody;
    model::Message kind = model::Message::None;
    BodyId receiver = kNoBody;
    bool struck = false;
    std::size_t loss = 0;   // index into losses_
  };
  std::vector<BusDrop> bus_drops_;
  double deadlock_after_s_ = 0.0;
  int max_hold_steps_ = 1;
  std::map<std::tuple<BodyId, MessageKind, int, BodyId>, std::uint64_t> held_since_;   // deliveries held, since when
  std::map<BodyId, std::pair<std::string, double>> last_receipt_;   // a receipt that changed nothing, and when
  std::set<std::size_t> knocked_;   // expects whose stall the replay injected for `jostle`
  double last_match_s_ = 0.0;
  double last_progress_s_ = 0.0;
  double done_at_s_ = 0.0;
  bool finished_ = false;
};

}  // namespace

ReplayResult replay_once(const ReplayScenario& scenario, const ReplayOptions& options, const ReplayPlacement& placement,
                         const ReplayControl& control) {
  Replayer r(scenario, options, placement, control);
  return r.run();
}

}  // namespace morphcheck::sim
