// The abstract model takes what the protocol core returns: in every step of
// every reachable state, each core input the step records is handled by the
// core (none refused), and the messages the step puts on the channels are
// exactly the core's outputs. The core is run again here on each recorded
// input, from the robot's local state decoded from the state before the
// step, and its outputs are compared with what the successor holds:
// - a free robot's one-shot (NewcomerStep::sent, not repeated in its next
//   state) is in flight to its face, and every new copy in flight is such a
//   one-shot or the last copy of a message the robot stopped repeating;
// - a face's MSG-Grant and MSG-ReleaseAck reach the free robot (unless lost),
//   and no robot is granted or acknowledged without them;
// - each MSG-NewRobotAttached copy comes from a neighbour whose core step
//   passed it on, carrying that step's count, and reaches every informed
//   neighbour it is passed to; the copies queued behind the organism info
//   carry the counts the core expects (hardened: one more each).

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "check_fixture.hpp"
#include "model_steps.hpp"

namespace morphcheck::testing {
namespace {

using model::CoreInput;
using model::Message;
using model::NewcomerEvent;
using model::NodeId;
using model::OrganismEvent;

struct Recorded {
  std::vector<std::uint64_t> words;
  model::Label label;
  std::vector<CoreInput> inputs;
};

struct Recorder final : model::SuccessorSink {
  int words;
  std::vector<Recorded> out;
  std::vector<CoreInput> pending;
  explicit Recorder(int w) : words(w) {}
  bool wants_inputs() const override { return true; }
  void inputs(const std::vector<CoreInput>& in) override { pending = in; }
  void operator()(const std::uint64_t* w, model::Label l) override {
    out.push_back({std::vector<std::uint64_t>(w, w + words), l, std::move(pending)});
    pending.clear();
  }
};

bool repeated(const model::Repeats& r, Message m) {
  return (m == Message::Expelling && r.expelling) || (m == Message::InRange && r.in_range) ||
         (m == Message::DockingReady && r.docking_ready) || (m == Message::Release && r.release);
}

bool pending(const model::SiteState& st, Message m) {
  return m == Message::InRange ? st.in_range_pending : st.ready_pending;
}

struct Tally {
  std::size_t states = 0, steps = 0, inputs = 0, refused = 0;
  std::size_t one_shots = 0, stale = 0, grants = 0, acks = 0, attached = 0, queued_with_count = 0;
};

/// One core input replayed: the core's step for it.
struct Replayed {
  const CoreInput* in = nullptr;
  bool handled = false;
  model::Newcomer free_before;
  model::NewcomerStep free;
  model::OrganismStep organism;
  int count_before = 0;  // organism robots: the count before this input
};

class StepChecker {
 public:
  StepChecker(const model::AbstractModel& m, Tally& t) : m_(m), t_(t) {}

  void check(const model::Decoded& d, const Recorded& r) {
    model::Decoded after;
    m_.decode(r.words.data(), after);
    const std::vector<Replayed> steps = replay(d, r);
    const std::string where = "step kind " + std::to_string(static_cast<int>(r.label.kind)) + " at site " + std::to_string(r.label.site);
    one_shots(d, after, r.label, steps, where);
    face_answers(r.label, steps, where);
    new_robot_attached(d, r.label, steps, where);
  }

 private:
  std::vector<Replayed> replay(const model::Decoded& d, const Recorded& r) {
    const model::ProtocolDef& def = m_.protocol();
    std::map<NodeId, model::OrganismRobot> robots;
    std::vector<Replayed> out;
    for (const CoreInput& in : r.inputs) {
      ++t_.inputs;
      Replayed x;
      x.in = &in;
      if (in.free_robot) {
        x.free_before = m_.free_robot(in.free_code).robot;
        x.free = model::newcomer_step(def, x.free_before, in.event.newcomer);
        x.handled = x.free.handled;
      } else {
        auto it = robots.find(in.node);
        if (it == robots.end()) it = robots.emplace(in.node, m_.organism_robot(d, in.node, m_.organism_count(d))).first;
        model::OrganismInput oi = in.event.organism;
        if (oi.event == OrganismEvent::InfoReceived && !in.event.sequence.empty()) oi.handover.sequence = in.event.sequence;
        x.count_before = it->second.count;
        x.organism = model::organism_step(def, m_.plan(), it->second, oi);
        x.handled = x.organism.handled;
        if (x.handled) it->second = x.organism.next;
      }
      if (!x.handled) {
        ++t_.refused;
        ADD_FAILURE() << "the core refused " << model::words_of(in.event).name << " for "
                      << (in.free_robot ? "a free robot" : "robot " + std::to_string(in.node)) << " in a step of kind "
                      << static_cast<int>(r.label.kind) << " at site " << int{r.label.site};
      }
      out.push_back(x);
    }
    return out;
  }

  /// IR one-shots: each the core sent is in flight (unless lost), and each
  /// new copy in flight is one the core sent or a stale copy.
  void one_shots(const model::Decoded& d, const model::Decoded& after, const model::Label& l,
                 const std::vector<Replayed>& steps, const std::string& where) {
    const model::ProtocolDef& def = m_.protocol();
    std::vector<std::pair<Message, int>> sent;  // one-shots, with the site they go to
    std::vector<std::pair<Message, int>> stale;
    for (const Replayed& x : steps) {
      if (!x.in->free_robot || !x.handled) continue;
      const Message m = x.free.sent;
      if (m != Message::None && !repeated(model::newcomer_repeats(def, x.free.next), m)) {
        ASSERT_TRUE(m == Message::InRange || m == Message::DockingReady) << where << ": a one-shot " << model::wire_name(m);
        ++t_.one_shots;
        if (l.delivered) sent.emplace_back(m, l.site);
        if (l.delivered && l.crosstalk) sent.emplace_back(m, l.crosstalk_site);
      }
      if (l.stale) {
        const model::Repeats was = model::newcomer_repeats(def, x.free_before), now = model::newcomer_repeats(def, x.free.next);
        for (Message m2 : {Message::InRange, Message::DockingReady}) {
          if (repeated(was, m2) && !repeated(now, m2)) stale.emplace_back(m2, l.site);
        }
      }
    }
    for (const auto& [m, s] : sent) {
      if (m_.site(d, s).face.status == model::FaceStatus::Filled) continue;
      EXPECT_TRUE(pending(m_.site(after, s), m)) << where << ": the core sent " << model::wire_name(m) << " to site " << s
                                                 << ", and the successor has no copy in flight";
    }
    for (int s = 0; s < static_cast<int>(m_.sites().size()); ++s) {
      for (Message m : {Message::InRange, Message::DockingReady}) {
        if (!pending(m_.site(after, s), m) || pending(m_.site(d, s), m)) continue;
        const std::pair<Message, int> copy{m, s};
        const bool by_core = std::find(sent.begin(), sent.end(), copy) != sent.end();
        const bool by_stale = std::find(stale.begin(), stale.end(), copy) != stale.end();
        EXPECT_TRUE(by_core || by_stale) << where << ": a copy of " << model::wire_name(m) << " to site " << s
                                         << " that no core step sent";
        t_.stale += by_stale && !by_core ? 1 : 0;
      }
    }
  }

  /// MSG-Grant and MSG-ReleaseAck: the face's outputs reach the robot.
  void face_answers(const model::Label& l, const std::vector<Replayed>& steps, const std::string& where) {
    int grants = 0, granted = 0, acks = 0, acked = 0;
    for (const Replayed& x : steps) {
      if (x.in->free_robot) {
        granted += x.in->event.newcomer == NewcomerEvent::Granted ? 1 : 0;
        acked += x.in->event.newcomer == NewcomerEvent::ReleaseAcked ? 1 : 0;
      } else if (x.in->event.organism.event == OrganismEvent::Face) {
        grants += x.organism.face.grant ? 1 : 0;
        acks += x.organism.face.ack_release ? 1 : 0;
      }
    }
    // A copy of MSG-InRange that was in flight when its sender left makes the
    // face grant itself to a robot that is not there any more: nobody hears it.
    const bool addressee_gone = l.kind == model::StepKind::ReceiveInRange;
    EXPECT_EQ(granted, l.delivered && !addressee_gone ? grants : 0) << where << ": MSG-Grant sent " << grants << ", heard " << granted;
    EXPECT_EQ(acked, acks) << where << ": MSG-ReleaseAck sent " << acks << ", heard " << acked;
    t_.grants += static_cast<std::size_t>(grants);
    t_.acks += static_cast<std::size_t>(acks);
  }

  /// MSG-NewRobotAttached: each copy heard was passed on by its sender's
  /// core step, with its count, and each copy passed on to an informed robot
  /// in organism mode is heard (the link lost by bus-loss excepted).
  void new_robot_attached(const model::Decoded& d, const model::Label& l, const std::vector<Replayed>& steps,
                          const std::string& where) {
    const organisms::Tree& tree = m_.instance().target;
    const bool counted = m_.protocol().strategy == model::Strategy::SingleEntry && m_.protocol().variant == model::Variant::Hardened;
    std::map<NodeId, const Replayed*> last_propagating;  // the latest core step of a robot that passes the copy on
    std::map<NodeId, const Replayed*> heard;
    NodeId informed_now = organisms::kNoNode;
    for (const Replayed& x : steps) {
      if (x.in->free_robot) continue;
      const model::OrganismInput& in = x.in->event.organism;
      const NodeId y = x.in->node;
      if (in.event == OrganismEvent::InfoReceived) informed_now = y;
      if (in.event == OrganismEvent::NewRobotAttached) {
        ++t_.attached;
        if (y == informed_now) {
          // Queued behind the info on the bus.
          EXPECT_EQ(in.attached_count, counted ? x.count_before + 1 : 0) << where << ": a queued copy's count";
          t_.queued_with_count += counted ? 1 : 0;
        } else {
          heard[y] = &x;
          const NodeId from = in.from_parent ? tree.node(y).parent : tree.node(y).child[static_cast<int>(in.side)];
          const auto it = last_propagating.find(from);
          if (it == last_propagating.end()) {
            ADD_FAILURE() << where << ": robot " << y << " heard MSG-NewRobotAttached that robot " << from << " did not pass on";
          } else {
            EXPECT_EQ(in.attached_count, it->second->organism.attached_count) << where << ": the count robot " << y << " heard";
          }
        }
      }
      if (x.handled && x.organism.propagate) last_propagating[y] = &x;
    }
    const NodeId cut = l.lost_link == 0 ? organisms::kNoNode : static_cast<NodeId>(l.lost_link - 1);
    for (const auto& [x, step] : last_propagating) {
      if (step->in->event.organism.event == OrganismEvent::InfoReceived ||
          (x == informed_now && step->in->event.organism.event == OrganismEvent::NewRobotAttached)) {
        continue;  // the newcomer's own copies: it has no children yet
      }
      const model::OrganismStep& os = step->organism;
      std::vector<NodeId> to;
      if (x != organisms::Tree::root() && !os.propagate_except_parent) to.push_back(tree.node(x).parent);
      for (model::Side side : organisms::kAllSides) {
        if (os.propagate_except_side && *os.propagate_except_side == side) continue;
        const NodeId c = tree.node(x).child[static_cast<int>(side)];
        if (c != organisms::kNoNode && m_.site_of_node(c) == m_.face_site(x, side)) to.push_back(c);
      }
      for (NodeId y : to) {
        if (y == cut || !m_.node_present(d, y) || !m_.in_organism(d, y)) continue;
        if (!m_.organism_robot(d, y, m_.organism_count(d)).informed) continue;
        EXPECT_TRUE(heard.count(y)) << where << ": robot " << x << " passed MSG-NewRobotAttached on to robot " << y
                                    << ", who did not hear it";
      }
    }
  }

  const model::AbstractModel& m_;
  Tally& t_;
};

Tally check_everywhere(const RunSpec& spec) {
  const model::AbstractModel model(instance_for(spec));
  const checker::ProtocolSystem system(model);
  Tally t;
  StepChecker checker(model, t);
  model::Decoded d;
  checker::test::for_each_reachable(system, [&](const std::vector<std::uint64_t>& state) {
    ++t.states;
    model.decode(state.data(), d);
    Recorder rec(model.words());
    try {
      model.successors(d, model.open_sites(d), rec);
    } catch (const model::ModelLimitation&) {
      return;  // a run the model does not represent (for_each_reachable counts it)
    }
    for (const Recorded& r : rec.out) {
      ++t.steps;
      checker.check(d, r);
    }
  });
  return t;
}

std::string name_of(const RunSpec& s) {
  return s.shape + " " + std::string(model::to_string(s.strategy)) + " " + std::string(model::to_string(s.variant)) +
         " K = " + std::to_string(s.free_robots) + " faults " + s.faults +
         (s.world == model::WorldKind::Permissive ? " permissive" : " exclusive");
}

TEST(CoreOutputs, HardenedSingleEntryQueuedCopiesCarryTheirCount) {
  // The instance where the copies queued behind the organism info used to
  // carry no count, and the core refused every one of them (729, with the
  // knock-out from the docking position, then the default; 507 without it).
  const RunSpec spec{.shape = "B0L0R0", .strategy = kSingle, .variant = model::Variant::Hardened, .free_robots = 2,
                     .faults = "jostle"};
  const Tally t = check_everywhere(spec);
  EXPECT_EQ(t.refused, 0u);
  EXPECT_EQ(t.queued_with_count, 729u);
  EXPECT_GT(t.attached, t.queued_with_count);
  EXPECT_GT(t.grants, 0u);
  EXPECT_GT(t.acks, 0u);
}

TEST(CoreOutputs, EveryStepSendsWhatTheCoreReturned) {
  const RunSpec specs[] = {
      {.shape = "B0L0R0", .strategy = kSingle, .variant = model::Variant::Paper, .free_robots = 2, .faults = "bus-loss"},
      {.shape = "B0L0R0", .strategy = kSingle, .variant = model::Variant::Hardened, .free_robots = 1,
       .faults = "stall,dock-fail,ir-loss", .world = model::WorldKind::Permissive},
      {.shape = "organism1", .strategy = kMultiple, .variant = model::Variant::Paper, .free_robots = 1,
       .faults = "ir-loss,crosstalk,dock-fail"},
      {.shape = "BL00", .strategy = kMultiple, .variant = model::Variant::Hardened, .free_robots = 2,
       .faults = "stall,ir-loss,crosstalk,death"},
      {.shape = "BL00", .strategy = kMultiple, .variant = model::Variant::Paper, .free_robots = 2,
       .faults = "stall,death", .world = model::WorldKind::Permissive},
      {.shape = "organism2", .strategy = kSingle, .variant = model::Variant::Hardened, .free_robots = 1,
       .faults = "bus-loss"},
  };
  for (const RunSpec& spec : specs) {
    SCOPED_TRACE(name_of(spec));
    const Tally t = check_everywhere(spec);
    EXPECT_GT(t.states, 100u);
    EXPECT_EQ(t.refused, 0u);
    EXPECT_GT(t.inputs, t.states);
    const bool paper = spec.variant == model::Variant::Paper;
    EXPECT_EQ(t.one_shots > 0, paper) << "paper's MSG-InRange and MSG-DockingReady are one-shots";
    EXPECT_EQ(t.grants > 0, !paper);
    EXPECT_GT(t.attached, 0u);
  }
}

}  // namespace
}  // namespace morphcheck::testing
