// The abstract model's transition relation as Z3 formulas. Each block below
// mirrors one step generator of model/src (free_robot_steps.cpp,
// face_steps.cpp, organism_steps.cpp) and takes every outcome from the
// model's own functions: the codebooks, newcomer_step, face_step,
// free_robot_after, the world's cells and the grid rule. What the explicit
// model computes from the free-robot slots (who heads for a face, who
// obstructs it, who holds its docking position) is a sum of counters here,
// so the formulas hold for any number of free robots.

#include "symbolic_encoding.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "morphcheck/model/strategy.hpp"

namespace morphcheck::checker {

using model::ChildPhase;
using model::Face;
using model::FaceEvent;
using model::FaceInput;
using model::FaceStatus;
using model::FreeRobot;
using model::Message;
using model::NewcomerEvent;
using model::SiteState;
using model::Spot;
using model::SwarmState;
using organisms::NodeId;
using organisms::Side;
using properties::PropertyId;

z3::expr_vector Frame::all() const {
  z3::expr_vector v(k.ctx());
  for (const auto& e : site) v.push_back(e);
  for (const auto& e : count) v.push_back(e);
  v.push_back(k);
  return v;
}

Frame SymbolicEncoding::make_frame(const std::string& prefix) {
  Frame f(ctx_);
  for (int s = 0; s < site_count_; ++s) f.site.push_back(ctx_.int_const(fmt::format("{}site{}", prefix, s).c_str()));
  for (int c = 1; c < codes_; ++c) f.count.push_back(ctx_.int_const(fmt::format("{}n{}", prefix, c).c_str()));
  f.k = ctx_.int_const(fmt::format("{}K", prefix).c_str());
  return f;
}

z3::expr SymbolicEncoding::rename(const z3::expr& e, const Frame& from, const Frame& to) const {
  z3::expr_vector a = from.all();
  z3::expr_vector b = to.all();
  z3::expr copy = e;
  return copy.substitute(a, b);
}

SymbolicEncoding::SymbolicEncoding(const model::AbstractModel& m)
    : m_(m), x_(ctx_), y_(ctx_), count_(ctx_), finished_(ctx_), complete_(ctx_), off_target_(ctx_), anyone_dead_(ctx_) {
  const model::Instance& inst = m_.instance();
  if (inst.protocol.strategy == model::Strategy::SingleEntry && inst.protocol.variant == model::Variant::Paper &&
      inst.faults.bus_loss) {
    throw SymbolicUnsupported(
        "--engine z3 does not encode single entry, paper variant, with bus-loss (robots falling out of step with "
        "the organism's count); use the explicit engine");
  }
  if (inst.target.size() > 16) throw SymbolicUnsupported("--engine z3 handles targets of at most 16 robots");
  site_count_ = static_cast<int>(m_.sites().size());
  codes_ = m_.free_codes();
  x_ = make_frame("");
  y_ = make_frame("next_");
  build_facts();
  build_free_rules();
  build_face_rules();
  build_start_rules();
  build_properties();
}

z3::expr SymbolicEncoding::sum(const std::vector<int>& codes) const {
  if (codes.empty()) return ctx_.int_val(0);
  z3::expr_vector v(ctx_);
  for (int c : codes) v.push_back(n(c));
  return z3::sum(v);
}

template <class Pred>
z3::expr SymbolicEncoding::site_is(int s, Pred pred) const {
  z3::expr_vector v(ctx_);
  int hits = 0;
  for (int k = 0; k < m_.site_codes(); ++k) {
    if (!pred(m_.site_record(k))) continue;
    v.push_back(x_.site[static_cast<std::size_t>(s)] == k);
    ++hits;
  }
  if (hits == m_.site_codes()) return ctx_.bool_val(true);
  if (hits == 0) return ctx_.bool_val(false);
  return z3::mk_or(v);
}

template <class Map>
z3::expr SymbolicEncoding::site_map(int s, Map map) const {
  // `map` returns the new record, or the old one where the step does not
  // apply (the rule's guard excludes those codes).
  z3::expr out = x_.site[static_cast<std::size_t>(s)];
  for (int k = 0; k < m_.site_codes(); ++k) {
    const SiteState& st = m_.site_record(k);
    const SiteState next = map(st);
    if (next == st) continue;
    int code = 0;
    try {
      code = m_.site_code(next);
    } catch (const std::logic_error&) {
      continue;  // a record no state has: the rule's guard excludes this code
    }
    out = z3::ite(x_.site[static_cast<std::size_t>(s)] == k, ctx_.int_val(code), out);
  }
  return out;
}

z3::expr SymbolicEncoding::present(NodeId node) const {
  if (node == organisms::Tree::root()) return ctx_.bool_val(true);
  const int s = m_.site_of_node(node);
  if (s < 0) return ctx_.bool_val(false);
  return site_is(s, [](const SiteState& st) { return st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom; });
}

z3::expr SymbolicEncoding::informed(NodeId node) const {
  if (node == organisms::Tree::root()) return ctx_.bool_val(true);
  const int s = m_.site_of_node(node);
  if (s < 0) return ctx_.bool_val(false);
  return site_is(s, [](const SiteState& st) { return st.child == ChildPhase::Informed; });
}

z3::expr SymbolicEncoding::in_organism(NodeId node) const {
  if (node == organisms::Tree::root()) return ctx_.bool_val(true);
  const int s = m_.site_of_node(node);
  if (s < 0) return ctx_.bool_val(false);
  return present(node) && !latched_[static_cast<std::size_t>(s)];
}

void SymbolicEncoding::build_facts() {
  const model::World& w = m_.world();
  const std::size_t nodes = m_.instance().target.size();
  // StepContext's per-site tallies, as sums of counters.
  std::vector<std::vector<int>> heading(site_count_), close(site_count_), aligning(site_count_), granted(site_count_),
      obstructing(site_count_), latched(site_count_), pose(site_count_);
  for (int c = 1; c < codes_; ++c) {
    const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(c));
    if (off_map(f)) continue;  // its site does not exist: the code never occurs
    if (f.dead) dead_codes_.push_back(c);
    const std::uint64_t obs = w.obstructs(f.site, f.spot, f.dead);
    for (int s = 0; s < site_count_; ++s) {
      if ((obs >> s) & 1u) obstructing[static_cast<std::size_t>(s)].push_back(c);
    }
    const auto fs = static_cast<std::size_t>(f.site);
    if (model::in_docking_pose(f)) pose[fs].push_back(c);
    if (f.locked) latched[fs].push_back(c);
    if (f.dead || f.locked || !model::has_site(f) || f.robot.state == SwarmState::Recover) continue;
    heading[fs].push_back(c);
    if (f.robot.state != SwarmState::LocateBeacon) close[fs].push_back(c);
    if (f.robot.state == SwarmState::Alignment) aligning[fs].push_back(c);
    if (f.robot.granted) granted[fs].push_back(c);
  }
  for (int s = 0; s < site_count_; ++s) {
    const auto i = static_cast<std::size_t>(s);
    heading_.push_back(sum(heading[i]));
    close_.push_back(sum(close[i]));
    aligning_.push_back(sum(aligning[i]));
    grantee_.push_back(sum(granted[i]) >= 1);
    obstructed_.push_back(sum(obstructing[i]) >= 1);
    latched_.push_back(sum(latched[i]) >= 1);
    pose_.push_back(sum(pose[i]) >= 1);
    // The slots are sorted by code, largest first: the first body in
    // docking pose has the largest code present.
    std::vector<int> codes = pose[i];
    std::sort(codes.begin(), codes.end(), std::greater<>());
    std::vector<std::pair<int, z3::expr>> top;
    z3::expr none_above = ctx_.bool_val(true);
    for (int c : codes) {
      top.emplace_back(c, none_above && n(c) >= 1);
      none_above = none_above && n(c) == 0;
    }
    top_pose_.push_back(std::move(top));
  }
  anyone_dead_ = sum(dead_codes_) >= 1;

  // The organism's facts from the site codes.
  z3::expr_vector filled(ctx_);
  for (int s = 0; s < site_count_; ++s) {
    filled.push_back(z3::ite(site_is(s, [](const SiteState& st) { return st.face.status == FaceStatus::Filled; }),
                             ctx_.int_val(1), ctx_.int_val(0)));
  }
  count_ = site_count_ == 0 ? ctx_.int_val(1) : ctx_.int_val(1) + z3::sum(filled);
  z3::expr_vector all_present(ctx_), all_informed(ctx_), off(ctx_);
  all_present.push_back(ctx_.bool_val(true));
  all_informed.push_back(ctx_.bool_val(true));
  off.push_back(ctx_.bool_val(false));
  for (NodeId node = 1; node < nodes; ++node) {
    all_present.push_back(present(node));
    all_informed.push_back(informed(node));
  }
  for (int s = 0; s < site_count_; ++s) {
    // A robot handed another node's count ends the run too (AbstractModel::off_target).
    off.push_back(site_is(s, [](const SiteState& st) { return st.child == ChildPhase::Misinformed; }));
    if (m_.sites()[static_cast<std::size_t>(s)].child != organisms::kNoNode) continue;
    off.push_back(site_is(s, [](const SiteState& st) { return st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom; }));
  }
  finished_ = z3::mk_and(all_present);
  off_target_ = z3::mk_or(off);
  complete_ = z3::mk_and(all_informed) && !off_target_;

  // The grid rule: per site, a table over the docked nodes it depends on.
  const std::uint32_t masks = 1u << (nodes - 1);
  std::vector<std::uint64_t> open_of(masks);
  for (std::uint32_t mask = 0; mask < masks; ++mask) open_of[mask] = m_.open_sites_for((mask << 1) | 1u);
  for (int s = 0; s < site_count_; ++s) {
    std::vector<int> relevant;
    for (std::size_t b = 0; b + 1 < nodes; ++b) {
      for (std::uint32_t mask = 0; mask < masks; ++mask) {
        if (((open_of[mask] ^ open_of[mask ^ (1u << b)]) >> s) & 1u) {
          relevant.push_back(static_cast<int>(b));
          break;
        }
      }
    }
    if (relevant.size() > 10) throw SymbolicUnsupported("--engine z3: a site's openness depends on too many robots");
    z3::expr_vector rows(ctx_);
    for (std::uint32_t r = 0; r < (1u << relevant.size()); ++r) {
      std::uint32_t mask = 0;
      z3::expr_vector lits(ctx_);
      for (std::size_t j = 0; j < relevant.size(); ++j) {
        const bool on = (r >> j) & 1u;
        if (on) mask |= 1u << relevant[j];
        const z3::expr p = present(static_cast<NodeId>(relevant[j] + 1));
        lits.push_back(on ? p : !p);
      }
      if ((open_of[mask] >> s) & 1u) rows.push_back(z3::mk_and(lits));
    }
    open_.push_back(rows.empty() ? ctx_.bool_val(false) : z3::mk_or(rows));
  }
}

void SymbolicEncoding::add_delta(Effect& e, int code, const z3::expr& d) const {
  auto it = e.delta.find(code);
  if (it == e.delta.end()) {
    e.delta.emplace(code, d);
  } else {
    it->second = it->second + d;
  }
}

void SymbolicEncoding::move(Effect& e, int from, const FreeRobot* to) const {
  add_delta(e, from, ctx_.int_val(-1));
  if (to) add_delta(e, m_.free_code(*to), ctx_.int_val(1));
}

void SymbolicEncoding::newcomer_unless_finished(Effect& e) const {
  add_delta(e, m_.flocking_code(), z3::ite(finished_, ctx_.int_val(0), ctx_.int_val(1)));
}

void SymbolicEncoding::add(const z3::expr& guard, const Effect& e, PropertyMask step_violations) {
  add(guard, e, step_violations, ctx_.bool_val(true));
}

void SymbolicEncoding::add(const z3::expr& guard, const Effect& e, PropertyMask step_violations, const z3::expr& step_bad) {
  // The model has no successor in a complete or off-target state.
  const z3::expr g = guard && !complete_ && !off_target_;
  z3::expr_vector eq(ctx_);
  for (int s = 0; s < site_count_; ++s) {
    const auto it = e.site.find(s);
    eq.push_back(y_.site[static_cast<std::size_t>(s)] == (it == e.site.end() ? x_.site[static_cast<std::size_t>(s)] : it->second));
  }
  for (int c = 1; c < codes_; ++c) {
    const auto it = e.delta.find(c);
    eq.push_back(y_.count[static_cast<std::size_t>(c - 1)] == (it == e.delta.end() ? n(c) : n(c) + it->second));
  }
  eq.push_back(y_.k == x_.k);
  rules_.push_back(Rule{g.simplify(), z3::mk_and(eq), step_violations, step_bad});
}

z3::expr SymbolicEncoding::with_face_open(int t) const {
  const model::ProtocolDef& def = m_.protocol();
  return site_map(t, [&](const SiteState& st) {
    const model::FaceStep fs = model::face_step(def, st.face, FaceEvent::Open);
    SiteState next = st;
    if (fs.handled) next.face = fs.next;
    return next;
  });
}

// --- free_robot_steps.cpp ---------------------------------------------------

void SymbolicEncoding::build_free_rules() {
  const model::ProtocolDef& def = m_.protocol();
  const model::FaultSet& faults = m_.instance().faults;
  const model::World& world = m_.world();
  const bool paper = def.variant == model::Variant::Paper;
  const bool hardened = !paper;
  const bool jostling = m_.instance().jostling;
  const z3::expr T = ctx_.bool_val(true);
  using Pending = bool SiteState::*;

  // crosstalk_faces(s): the neighbour faces a copy can reach, if they recruit.
  auto crosstalk_sites = [&](int s) {
    std::vector<int> out;
    if (!faults.crosstalk) return out;
    const model::Site& site = m_.sites()[static_cast<std::size_t>(s)];
    for (Side side : organisms::kAllSides) {
      if (side == site.side || (side != Side::Back && site.side != Side::Back)) continue;
      const int t = m_.face_site(site.recruiter, side);
      if (t >= 0) out.push_back(t);
    }
    return out;
  };
  auto recruiting_at = [&](int t) { return site_is(t, [](const SiteState& st) { return model::recruiting(st.face); }); };
  auto put = [&](Pending p) {
    return [p](const SiteState& st) {
      SiteState ns = st;
      if (ns.face.status != FaceStatus::Filled) ns.*p = true;
      return ns;
    };
  };

  for (int c = 1; c < codes_; ++c) {
    const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(c));
    if (off_map(f)) continue;  // its site does not exist: the code never occurs
    if (f.dead) continue;
    const int s = f.site;
    const auto si = static_cast<std::size_t>(s);
    const z3::expr has = n(c) >= 1;

    // robot_step: the core's step for this robot and event; `extra` adds the
    // rules for its outcomes from the guard and the robot's move.
    auto robot_step = [&](NewcomerEvent ev, int site, const z3::expr& guard, auto&& extra) {
      const model::NewcomerStep step = model::newcomer_step(def, f.robot, ev);
      if (!step.handled) return;
      const FreeRobot next = m_.free_robot_after(f, step.next, ev, site);
      Effect e;
      try {
        move(e, c, step.joins_organism ? nullptr : &next);
      } catch (const std::logic_error&) {
        return;  // a record outside the codebook: a code no reachable state has
      }
      extra(guard, e);
    };
    auto plain = [&](const z3::expr& g, const Effect& e) { add(g, e); };
    auto self_loop = [&](const z3::expr& g) { add(g, Effect{}); };
    auto lost_copy = [&](Message kind, const z3::expr& g) {
      if (faults.loses(kind)) self_loop(g);
    };
    auto ignored_crosstalk = [&](const z3::expr& g) {
      for (int t : crosstalk_sites(s)) self_loop(g && recruiting_at(t));
    };
    // send_one_shot: paper leaves the message in flight (and maybe on a
    // neighbouring face, or lost); hardened repeats it.
    auto send_one_shot = [&](Pending pending, Message kind, PropertyMask viol, z3::expr bad) {
      return [&, pending, kind, viol, bad](const z3::expr& g, const Effect& moved) {
        if (!paper) { add(g, moved, viol, bad); return; }
        Effect e = moved;
        e.site.insert_or_assign(s, site_map(s, put(pending)));
        add(g, e, viol, bad);
        for (int t : crosstalk_sites(s)) {
          Effect x = moved;
          x.site.insert_or_assign(s, site_map(s, put(pending)));
          x.site.insert_or_assign(t, site_map(t, put(pending)));
          add(g && recruiting_at(t), x, viol, bad);
        }
        if (faults.loses(kind)) add(g, moved, viol, bad);
      };
    };
    // with_stale_copy: a hardened robot that stops repeating may leave a copy.
    auto with_stale_copy = [&](Pending pending, auto applies) {
      return [&, pending, applies](const z3::expr& g, const Effect& moved) {
        add(g, moved);
        const z3::expr stale_ok = site_is(s, [&](const SiteState& st) { return applies(st) && !(st.*pending); });
        Effect e = moved;
        e.site.insert_or_assign(s, site_map(s, [&](const SiteState& st) {
          SiteState ns = st;
          if (applies(st) && !(st.*pending)) ns.*pending = true;
          return ns;
        }));
        add(g && stale_ok, e);
      };
    };
    auto joined = [&](const z3::expr& g, const Effect& moved) {
      // clear_free: the robot leaves the multiset whatever the core made of it.
      Effect e;
      add_delta(e, c, ctx_.int_val(-1));
      (void)moved;
      newcomer_unless_finished(e);
      add(g, e);
    };
    auto die = [&] {
      if (!faults.death || f.spot == Spot::Away || (!world.has_bodies() && f.robot.state != SwarmState::Docking)) return;
      FreeRobot body = f;
      body.dead = true;
      body.robot.releasing = false;
      Effect e;
      move(e, c, &body);
      newcomer_unless_finished(e);
      add(has && !anyone_dead_, e);
    };
    // As StepContext::may_stall_aligning and may_stall_docking.
    auto may_stall = [&](bool jostled) {
      z3::expr g = ctx_.bool_val(faults.stall);
      if (jostled) g = g || close_[si] >= 2;
      return g;
    };
    const z3::expr beacon = site_is(s, [](const SiteState& st) { return st.face.beacon; });
    const z3::expr recruits = site_is(s, [](const SiteState& st) { return model::recruits(st.face); });

    switch (f.robot.state) {
      case SwarmState::Flocking:
        for (int t = 0; t < site_count_; ++t) {
          const z3::expr g = has && site_is(t, [](const SiteState& st) { return model::recruits(st.face); }) && open(t);
          robot_step(NewcomerEvent::HeardRecruitment, t, g, plain);
        }
        break;
      case SwarmState::LocateBeacon: {
        robot_step(NewcomerEvent::RecruitmentGone, s,
                   has && (!recruits || !open(s) || heading_[si] >= 2 || ctx_.bool_val(faults.loses(Message::Recruitment))), plain);
        robot_step(NewcomerEvent::BeaconSeen, s, has && beacon && open(s) && !obstructed_[si],
                   send_one_shot(&SiteState::in_range_pending, Message::InRange, 0, T));
        if (faults.stall) robot_step(NewcomerEvent::Stalled, s, has, plain);
        break;
      }
      case SwarmState::Alignment: {
        const bool granted = f.robot.granted;
        auto leave = with_stale_copy(&SiteState::in_range_pending,
                                     [hardened, granted](const SiteState& st) { return hardened && !granted && model::recruiting(st.face); });
        robot_step(NewcomerEvent::BeaconLost, s, has && (!beacon || obstructed_[si]), leave);
        const z3::expr expelling =
            paper ? aligning_[si] >= 2 : site_is(s, [&](const SiteState& st) { return model::expels(def, st.face); });
        robot_step(NewcomerEvent::HeardExpelling, s, has && expelling, leave);
        lost_copy(Message::Expelling, has && expelling);
        if (hardened && !granted) {
          for (bool g : {false, true}) {
            const z3::expr lit = g ? grantee_[si] : !grantee_[si];
            const FaceInput heard{true, !g};
            auto grants = [&](const SiteState& st) {
              const model::FaceStep fs = m_.tabulated_face_step(st.face, FaceEvent::InRangeReceived, heard);
              return fs.handled && fs.grant;
            };
            auto granted_site = [&](const SiteState& st) {
              SiteState ns = st;
              if (grants(st)) ns.face = m_.tabulated_face_step(st.face, FaceEvent::InRangeReceived, heard).next;
              return ns;
            };
            robot_step(NewcomerEvent::Granted, s, has && lit && site_is(s, grants), [&](const z3::expr& gd, const Effect& moved) {
              Effect e = moved;
              e.site.insert_or_assign(s, site_map(s, granted_site));
              add(gd, e);
              if (!faults.loses(Message::Grant)) return;
              // The grant lost: the face is reserved all the same (unless that changes nothing).
              add(gd && site_is(s, [&](const SiteState& st) { return granted_site(st) == st; }), Effect{});
              Effect only_site;
              only_site.site.insert_or_assign(s, site_map(s, granted_site));
              add(gd && site_is(s, [&](const SiteState& st) { return grants(st) && granted_site(st) != st; }), only_site);
            });
          }
          lost_copy(Message::InRange, has);
          ignored_crosstalk(has);
        }
        const PropertyMask overlap = properties::bit(PropertyId::NoOverlap);
        robot_step(NewcomerEvent::Aligned, s, has && beacon && !obstructed_[si],
                   send_one_shot(&SiteState::ready_pending, Message::DockingReady, overlap, !open(s)));
        robot_step(NewcomerEvent::Stalled, s, has && may_stall(jostling), leave);
        die();
        break;
      }
      case SwarmState::Docking: {
        if (f.locked) {
          robot_step(NewcomerEvent::LockSensed, s, has, joined);
          break;
        }
        auto leave_docking = with_stale_copy(&SiteState::ready_pending, [hardened](const SiteState& st) {
          return hardened && st.face.status == FaceStatus::Reserved;
        });
        robot_step(NewcomerEvent::Stalled, s, has && may_stall(faults.jostle), leave_docking);
        // As StepContext::may_give_up_docking: the controller's give-up, the core's Stalled.
        const model::DockingGiveUp give_up = m_.instance().docking_give_up;
        const z3::expr gives_up =
            site_is(s, [&](const SiteState& st) { return model::may_give_up_docking(def, faults, give_up, st); });
        robot_step(NewcomerEvent::Stalled, s, has && gives_up, leave_docking);
        if (hardened) ignored_crosstalk(has);
        die();
        break;
      }
      case SwarmState::Recover:
        if (f.locked) {
          robot_step(NewcomerEvent::LockSensed, s, has, joined);
          die();
          break;
        }
        if (!f.robot.releasing) {
          robot_step(NewcomerEvent::Recovered, 0, has, plain);
        } else {
          for (bool g : {false, true}) {
            const z3::expr lit = g ? grantee_[si] : !grantee_[si];
            auto input = [g](const SiteState& st) { return FaceInput{true, st.face.status == FaceStatus::Reserved && !g}; };
            auto acks = [&](const SiteState& st) {
              const model::FaceStep fs = m_.tabulated_face_step(st.face, FaceEvent::ReleaseReceived, input(st));
              return fs.handled && fs.ack_release;
            };
            auto released = [&](const SiteState& st) {
              SiteState ns = st;
              if (!acks(st)) return ns;
              ns.face = m_.tabulated_face_step(st.face, FaceEvent::ReleaseReceived, input(st)).next;
              if (ns.face.status != FaceStatus::Reserved) ns.ready_pending = false;
              return ns;
            };
            const z3::expr gd = has && lit && site_is(s, acks);
            robot_step(NewcomerEvent::ReleaseAcked, s, gd, [&](const z3::expr& g2, const Effect& moved) {
              Effect e = moved;
              e.site.insert_or_assign(s, site_map(s, released));
              add(g2, e);
            });
            lost_copy(Message::Release, gd);
            ignored_crosstalk(gd);
          }
        }
        die();
        break;
    }
  }
}

// --- face_steps.cpp and lock_steps ------------------------------------------

void SymbolicEncoding::build_face_rules() {
  const model::ProtocolDef& def = m_.protocol();
  const model::FaultSet& faults = m_.instance().faults;
  const model::World& world = m_.world();
  const bool paper = def.variant == model::Variant::Paper;
  const bool multiple = def.strategy == model::Strategy::MultipleEntries;

  auto skip_unknown = [](auto&& build) {
    try {
      build();
    } catch (const std::logic_error&) {
    }
  };
  for (int s = 0; s < site_count_; ++s) {
    const auto si = static_cast<std::size_t>(s);
    const model::Site& site = m_.sites()[si];
    for (int k = 0; k < m_.site_codes(); ++k) {
      const SiteState& st = m_.site_record(k);
      const bool inert = st.face.status == FaceStatus::Closed ||
                         (st.face.status == FaceStatus::Filled && st.child != ChildPhase::AwaitInfo);
      if (inert) continue;
      const z3::expr at = x_.site[si] == k;

      // The lock a face event started: closes on the first body in docking
      // pose (or on nobody), pushes the bodies in the docking cell out.
      auto lock = [&](const z3::expr& g, const SiteState& base, FaceEvent ev, FaceInput in) {
        const model::FaceStep heard = m_.tabulated_face_step(st.face, ev, in);
        const model::FaceStep closed = m_.tabulated_face_step(heard.next, FaceEvent::LockClosed, {});
        if (!closed.handled) throw std::logic_error("a lock started on a face that cannot close it");
        SiteState ns = base;
        ns.face = closed.next;
        ns.in_range_pending = false;
        ns.ready_pending = false;
        // A record outside the codebooks (std::logic_error from a lookup)
        // belongs to no state: the explicit model never builds it from a
        // state it reaches, and the rule that would is left out.
        skip_unknown([&] {
          SiteState phantom = ns;
          phantom.child = ChildPhase::Phantom;
          Effect e;
          e.site.emplace(s, ctx_.int_val(m_.site_code(phantom)));
          add(g && !pose_[si], e, properties::bit(PropertyId::LockOnSender));
        });
        // Single entry: the count handed over (the organism's, the new robot
        // included) other than the node's gives the child another ID
        // (organism_steps.cpp: Misinformed, the run ends).
        const bool counted = !multiple && site.child != organisms::kNoNode;
        for (const auto& [target_code, top] : top_pose_[si]) skip_unknown([&, target = target_code, is_top = top] {
          SiteState awaiting = ns;
          awaiting.child = ChildPhase::AwaitInfo;
          SiteState misinformed = ns;
          misinformed.child = ChildPhase::Misinformed;
          Effect e;
          e.site.emplace(s, counted ? z3::ite(count_ + 1 == m_.node_handover_count(site.child), ctx_.int_val(m_.site_code(awaiting)),
                                              ctx_.int_val(m_.site_code(misinformed)))
                                    : ctx_.int_val(m_.site_code(awaiting)));
          FreeRobot latched = m_.free_robot(static_cast<std::uint16_t>(target));
          latched.locked = true;
          move(e, target, &latched);
          z3::expr_vector blocked(ctx_);
          blocked.push_back(ctx_.bool_val(true));
          for (int c = 1; c < codes_; ++c) {
            const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(c));
            if (off_map(f)) continue;  // its site does not exist: the code never occurs
            if (!world.in_docking_cell(f.site, f.spot, s)) continue;
            const z3::expr moved = c == target ? n(c) - 1 : n(c);
            int out_code = 0;
            try {
              if (f.dead) {
                out_code = m_.free_code(FreeRobot{true, model::Newcomer{}, 0, Spot::Away, false, true});
              } else {
                const model::NewcomerStep stalled = model::newcomer_step(def, f.robot, NewcomerEvent::Stalled);
                FreeRobot out = f;
                if (stalled.handled) out.robot = stalled.next;
                out.spot = Spot::Away;
                out_code = m_.free_code(out);
              }
            } catch (const std::logic_error&) {
              // The explicit model stops with an internal error on such a
              // push (a record outside its codebook): no step here either.
              blocked.push_back(n(c) == 0 || (c == target ? n(c) == 1 : ctx_.bool_val(false)));
              continue;
            }
            add_delta(e, c, -moved);
            add_delta(e, out_code, moved);
          }
          add(g && is_top && z3::mk_and(blocked), e);
        });
        if (faults.dock_fail) skip_unknown([&] {
          const model::FaceStep failed = m_.tabulated_face_step(heard.next, FaceEvent::LockFailed, {});
          SiteState nf = base;
          nf.face = failed.handled ? failed.next : heard.next;
          Effect e;
          e.site.emplace(s, ctx_.int_val(m_.site_code(nf)));
          add(g, e);
        });
      };
      auto face_only = [&](FaceEvent ev, FaceInput in, SiteState base, const z3::expr& g) { skip_unknown([&] {
        const model::FaceStep& fs = m_.tabulated_face_step(st.face, ev, in);
        if (fs.handled && fs.try_lock) {
          lock(g, base, ev, in);
          return;
        }
        if (fs.handled) base.face = fs.next;
        if (base == st) return;
        Effect e;
        e.site.emplace(s, ctx_.int_val(m_.site_code(base)));
        add(g, e);
      }); };

      if (st.in_range_pending) {
        SiteState base = st;
        base.in_range_pending = false;
        face_only(FaceEvent::InRangeReceived, FaceInput{true, false}, base, at);
      }
      if (paper) {
        face_only(FaceEvent::TimerExpired, {}, st, at);
      } else if (st.face.status == FaceStatus::Reserved) {
        SiteState base = st;
        base.ready_pending = false;
        face_only(FaceEvent::GrantTimeout, {}, base, at && !grantee_[si]);
      }
      if (st.ready_pending) {
        SiteState base = st;
        base.ready_pending = false;
        face_only(FaceEvent::DockingReadyReceived, FaceInput{true, false}, base, at && pose_[si]);
        face_only(FaceEvent::DockingReadyReceived, FaceInput{false, false}, base, at && !pose_[si]);
      }
      if (!paper) {
        for (const auto& [p, is_top] : top_pose_[si]) {
          const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(p));
          if (f.robot.state != SwarmState::Docking || !f.robot.granted || f.dead) continue;
          face_only(FaceEvent::DockingReadyReceived, FaceInput{true, true}, st, at && is_top);
          if (faults.loses(Message::DockingReady)) add(at && is_top, Effect{});
        }
      }
      if (st.face.status == FaceStatus::Filled && st.child == ChildPhase::AwaitInfo && site.child != organisms::kNoNode) skip_unknown([&] {
        const NodeId child = site.child;
        const z3::expr g = at && in_organism(child);
        // InfoReceived is handled by a robot not yet informed; multiple
        // entries it opens its branch faces at once.
        SiteState ns = st;
        ns.child = ChildPhase::Informed;
        Effect e;
        e.site.emplace(s, ctx_.int_val(m_.site_code(ns)));
        if (multiple) {
          for (Side side : model::faces_to_open(m_.node_sequence(child))) {
            const int t = m_.face_site(child, side);
            if (t < 0) throw std::logic_error("the protocol core opened a face the model has no site for");
            if (t != s) e.site.insert_or_assign(t, with_face_open(t));
          }
        }
        add(g && !informed(child), e);
        if (faults.bus_loss) {
          if (paper) {
            SiteState lost = st;
            lost.child = ChildPhase::InfoLost;
            Effect l;
            l.site.emplace(s, ctx_.int_val(m_.site_code(lost)));
            add(g, l);
          } else {
            add(g, Effect{});
          }
        }
      });
    }
  }
}

// --- recruitment_starts -------------------------------------------------------

void SymbolicEncoding::build_start_rules() {
  const model::ProtocolDef& def = m_.protocol();
  const bool single = def.strategy == model::Strategy::SingleEntry;
  const std::size_t nodes = m_.instance().target.size();
  auto openable = [&](int t) {
    return site_is(t, [&](const SiteState& st) { return model::face_step(def, st.face, FaceEvent::Open).handled; });
  };
  for (NodeId robot = 0; robot < nodes; ++robot) {
    // The faces due: multiple entries the node's branches, single entry the
    // entry the organism's count points at (one table row per count).
    std::vector<std::pair<model::SideList, std::vector<int>>> due;  // sides, counts
    if (single) {
      for (int count = 1; count <= site_count_ + 1; ++count) {
        const model::SideList sides = model::due_faces(def, m_.plan(), m_.node_identity(robot), count);
        auto it = std::find_if(due.begin(), due.end(), [&](const auto& d) { return d.first == sides; });
        if (it == due.end()) {
          due.push_back({sides, {count}});
        } else {
          it->second.push_back(count);
        }
      }
    } else {
      due.push_back({model::faces_to_open(m_.node_sequence(robot)), {}});
    }
    for (const auto& [sides, counts] : due) {
      if (sides.empty()) continue;
      z3::expr_vector any(ctx_);
      Effect e;
      for (Side side : sides) {
        const int t = m_.face_site(robot, side);
        if (t < 0) throw std::logic_error("the protocol core opened a face the model has no site for");
        any.push_back(openable(t));
        e.site.insert_or_assign(t, with_face_open(t));
      }
      z3::expr g = in_organism(robot) && informed(robot) && z3::mk_or(any);
      if (single) {
        z3::expr_vector at(ctx_);
        for (int count : counts) at.push_back(count_ == count);
        g = g && z3::mk_or(at);
      }
      add(g, e);
    }
  }
}

// --- the properties (properties/src/evaluate.cpp) ---------------------------

void SymbolicEncoding::build_properties() {
  const model::Instance& inst = m_.instance();
  const organisms::Tree& tree = inst.target;
  const model::World& w = m_.world();
  const std::size_t nodes = tree.size();
  state_bad_.assign(properties::kPropertyCount, ctx_.bool_val(false));
  step_bad_.assign(properties::kPropertyCount, ctx_.bool_val(false));
  auto filled_robot = [](const SiteState& st) { return st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom; };

  // no-double-docking
  {
    z3::expr_vector bad(ctx_);
    for (int s = 0; s < site_count_; ++s) {
      std::vector<int> docking, unlocked;
      for (int c = 1; c < codes_; ++c) {
        const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(c));
        if (off_map(f)) continue;  // its site does not exist: the code never occurs
        if (f.robot.state != SwarmState::Docking || f.site != s) continue;
        docking.push_back(c);
        if (!f.locked) unlocked.push_back(c);
      }
      if (docking.empty()) continue;
      bad.push_back(sum(docking) >= 2);
      if (!unlocked.empty()) bad.push_back(sum(unlocked) >= 1 && site_is(s, filled_robot));
    }
    state_bad_[static_cast<std::size_t>(PropertyId::NoDoubleDocking)] = bad.empty() ? ctx_.bool_val(false) : z3::mk_or(bad);
  }
  // no-overlap: free bodies (exclusive world) and organism robots on one cell.
  {
    z3::expr_vector bad(ctx_);
    if (w.has_bodies()) {
      for (int c = 1; c < codes_; ++c) {
        const FreeRobot& f = m_.free_robot(static_cast<std::uint16_t>(c));
        if (off_map(f)) continue;  // its site does not exist: the code never occurs
        const auto cell = !f.locked ? w.cell(f.site, f.spot) : std::nullopt;
        if (!cell) continue;
        const z3::expr has = n(c) >= 1;
        if (inst.grid.socket && *cell == organisms::kSocketCell) bad.push_back(has);
        for (NodeId node = 0; node < nodes; ++node) {
          if (m_.layout().placement(node).cell == *cell) bad.push_back(has && present(node));
        }
        for (int d = c; d < codes_; ++d) {
          const FreeRobot& g = m_.free_robot(static_cast<std::uint16_t>(d));
          if (off_map(g)) continue;
          if (g.locked || !w.same_cell(f.site, f.spot, g.site, g.spot)) continue;
          if (f.site == g.site && f.spot == Spot::Approach && g.spot == Spot::Approach) continue;
          bad.push_back(d == c ? n(c) >= 2 : has && n(d) >= 1);
        }
      }
    }
    for (NodeId a = 0; a < nodes; ++a) {
      const organisms::Cell ca = m_.layout().placement(a).cell;
      if (inst.grid.socket && ca == organisms::kSocketCell) bad.push_back(present(a));
      for (NodeId b = 0; b < nodes; ++b) {
        if (a != b && m_.layout().placement(b).cell == ca) bad.push_back(present(a) && present(b));
      }
    }
    state_bad_[static_cast<std::size_t>(PropertyId::NoOverlap)] = bad.empty() ? ctx_.bool_val(false) : z3::mk_or(bad);
  }
  // shape-correct
  {
    z3::expr_vector bad(ctx_);
    for (int s = 0; s < site_count_; ++s) {
      if (m_.sites()[static_cast<std::size_t>(s)].child == organisms::kNoNode) bad.push_back(site_is(s, filled_robot));
      bad.push_back(site_is(s, [](const SiteState& st) { return st.child == ChildPhase::Misinformed; }));
    }
    for (NodeId c = 1; c < nodes; ++c) {
      const bool correct = inst.protocol.strategy == model::Strategy::MultipleEntries ? m_.node_sequence(c) == tree.subtree_sequence(c)
                                                                                     : m_.node_identity(c) == c;
      if (!correct && m_.site_of_node(c) >= 0) bad.push_back(informed(c));
    }
    state_bad_[static_cast<std::size_t>(PropertyId::ShapeCorrect)] = bad.empty() ? ctx_.bool_val(false) : z3::mk_or(bad);
  }
  // beacon-discipline
  {
    const bool single = inst.protocol.strategy == model::Strategy::SingleEntry;
    z3::expr_vector bad(ctx_);
    for (int s = 0; s < site_count_; ++s) {
      const model::Site& site = m_.sites()[static_cast<std::size_t>(s)];
      const z3::expr beacon = site_is(s, [](const SiteState& st) { return st.face.beacon; });
      bad.push_back(site_is(s, [](const SiteState& st) { return st.face.beacon && st.face.status == FaceStatus::Filled; }));
      if (site.child == organisms::kNoNode) bad.push_back(beacon);
      bad.push_back(beacon && !open(s));
      if (single) {
        const auto& plan = m_.plan().recruitment;
        z3::expr_vector current(ctx_);
        for (std::size_t i = 0; i < plan.size(); ++i) {
          if (plan[i].recruiter == site.recruiter && plan[i].side == site.side) current.push_back(count_ == static_cast<int>(i) + 1);
        }
        bad.push_back(beacon && !(current.empty() ? ctx_.bool_val(false) : z3::mk_or(current)));
      }
    }
    state_bad_[static_cast<std::size_t>(PropertyId::BeaconDiscipline)] = bad.empty() ? ctx_.bool_val(false) : z3::mk_or(bad);
  }
  // no-deadlock: no rule enabled, and the run may not end here.
  {
    z3::expr_vector enabled(ctx_);
    for (const Rule& r : rules_) enabled.push_back(r.guard);
    state_bad_[static_cast<std::size_t>(PropertyId::NoDeadlock)] =
        !(enabled.empty() ? ctx_.bool_val(false) : z3::mk_or(enabled)) && !complete_ && !off_target_;
  }
  // Step properties: no-overlap (Align into a site not open), lock-on-sender (a lock closing on nobody).
  for (PropertyId p : {PropertyId::NoOverlap, PropertyId::LockOnSender}) {
    z3::expr_vector steps(ctx_);
    for (const Rule& r : rules_) {
      if (r.step_violations & properties::bit(p)) steps.push_back(r.guard && r.step_bad && r.effect);
    }
    if (!steps.empty()) step_bad_[static_cast<std::size_t>(p)] = z3::mk_or(steps);
  }
}

z3::expr SymbolicEncoding::initial() const {
  z3::expr_vector v(ctx_);
  for (const auto& s : x_.site) v.push_back(s == 0);
  for (int c = 1; c < codes_; ++c) v.push_back(c == m_.flocking_code() ? n(c) == x_.k : n(c) == 0);
  v.push_back(x_.k >= 1);
  return z3::mk_and(v);
}

z3::expr SymbolicEncoding::domain() const {
  z3::expr_vector v(ctx_);
  for (const auto& s : x_.site) {
    v.push_back(s >= 0);
    v.push_back(s < m_.site_codes());
  }
  for (const auto& c : x_.count) v.push_back(c >= 0);
  v.push_back(x_.k >= 1);
  return z3::mk_and(v);
}

z3::expr SymbolicEncoding::transition() const {
  z3::expr_vector v(ctx_);
  for (const Rule& r : rules_) v.push_back(r.guard && r.effect);
  return v.empty() ? ctx_.bool_val(false) : z3::mk_or(v);
}

z3::expr SymbolicEncoding::state_bad(PropertyId p) const { return state_bad_[static_cast<std::size_t>(p)]; }
z3::expr SymbolicEncoding::step_bad(PropertyId p) const { return step_bad_[static_cast<std::size_t>(p)]; }

z3::expr SymbolicEncoding::equals(const Frame& f, const SymbolicState& s) {
  z3::expr_vector v(ctx_);
  for (std::size_t i = 0; i < f.site.size(); ++i) v.push_back(f.site[i] == s.site[i]);
  for (std::size_t i = 0; i < f.count.size(); ++i) v.push_back(f.count[i] == s.count[i]);
  return z3::mk_and(v);
}

SymbolicState SymbolicEncoding::read(const z3::model& mdl, const Frame& f) const {
  SymbolicState s;
  for (const auto& e : f.site) s.site.push_back(mdl.eval(e, true).get_numeral_int());
  for (const auto& e : f.count) s.count.push_back(mdl.eval(e, true).get_numeral_int());
  return s;
}

}  // namespace morphcheck::checker
