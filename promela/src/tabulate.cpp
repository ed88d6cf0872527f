// Tabulates the abstract model's steps by their footprint (footprint.hpp):
// the instance is explored once, breadth first, with the model's own
// successor function, and every state adds, for every site, the steps at
// that site under that state's footprint key. A key met again must bring
// the same steps, or the footprint does not determine them and the export
// stops: that check is what makes the Promela model the same model rather
// than a picture of our state graph.

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "footprint.hpp"
#include "table.hpp"

namespace morphcheck::promela {

namespace detail {

using model::ChildPhase;
using model::Decoded;
using model::FaceStatus;

Footprint::Footprint(const model::AbstractModel& m) : m_(m), slots_(m.free_slots()) {
  const auto& sites = m.sites();
  const auto& inst = m.instance();
  tracks_sync_ = inst.protocol.strategy == model::Strategy::SingleEntry && inst.protocol.variant == model::Variant::Paper &&
                 inst.faults.bus_loss;
  for (std::size_t s = 0; s < sites.size(); ++s) {
    std::set<int> n{static_cast<int>(s)};
    auto faces_of = [&](organisms::NodeId node) {
      for (organisms::Side side : organisms::kAllSides) {
        const int t = m.face_site(node, side);
        if (t >= 0) n.insert(t);
      }
      if (node != organisms::Tree::root() && m.site_of_node(node) >= 0) n.insert(m.site_of_node(node));
    };
    faces_of(sites[s].recruiter);
    if (sites[s].child != organisms::kNoNode && m.site_of_node(sites[s].child) == static_cast<int>(s)) faces_of(sites[s].child);
    sites_.emplace_back(n.begin(), n.end());
  }
  const auto n = static_cast<organisms::NodeId>(inst.target.size());
  target_nodes_ = static_cast<int>(n) - 1;
  for (organisms::NodeId node = 1; node < n; ++node) {
    if (m.site_of_node(node) < 0) target_nodes_ = 255;
  }
}

int Footprint::informed(const Decoded& d) const { return std::popcount(informed_mask(d) & ~1u); }

std::uint32_t Footprint::informed_mask(const Decoded& d) const {
  std::uint32_t mask = 1;
  const auto n = static_cast<organisms::NodeId>(m_.instance().target.size());
  for (organisms::NodeId node = 1; node < n; ++node) {
    const int s = m_.site_of_node(node);
    if (s >= 0 && m_.site(d, s).child == ChildPhase::Informed) mask |= 1u << node;
  }
  return mask;
}

int Footprint::off_target(const Decoded& d) const {
  int off = 0;
  for (std::size_t s = 0; s < m_.sites().size(); ++s) {
    const model::SiteState& st = m_.site(d, static_cast<int>(s));
    off += st.child == ChildPhase::Misinformed;  // handed another node's count: the run ends too
    if (m_.sites()[s].child != organisms::kNoNode) continue;
    off += st.face.status == FaceStatus::Filled && st.child != ChildPhase::Phantom;
  }
  return off;
}

Values Footprint::key(const Decoded& d, int s) const {
  Values k;
  for (int t : sites(s)) k.push_back(d.site_code[static_cast<std::size_t>(t)]);
  for (int i = 0; i < slots_; ++i) k.push_back(d.free_code[static_cast<std::size_t>(i)]);
  k.push_back(m_.present_nodes(d));
  k.push_back(m_.organism_count(d));
  if (tracks_sync_) {
    k.push_back(d.out_of_sync);
    k.push_back(informed_mask(d));
  }
  return k;
}

Values Footprint::effect(const Decoded& before, const Decoded& after, int s, properties::PropertyMask step_bits,
                         properties::PropertyMask state_bits) const {
  const std::vector<int>& mine = sites(s);
  for (int t = 0; t < site_count(); ++t) {
    if (before.site_code[static_cast<std::size_t>(t)] != after.site_code[static_cast<std::size_t>(t)] &&
        !std::binary_search(mine.begin(), mine.end(), t)) {
      throw ExportError(fmt::format("a step at site {} changed site {}, outside the footprint of site {}", s, t, s));
    }
  }
  Values e = key(after, s);
  e.push_back(informed(after) - informed(before));
  e.push_back(off_target(after) - off_target(before));
  e.push_back(step_bits);
  e.push_back(state_bits);
  return e;
}

namespace {

struct WordsHash {
  std::size_t operator()(const model::StateWords& w) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::uint64_t x : w) h = (h ^ x) * 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

struct Collect final : model::SuccessorSink {
  int words = 1;
  std::vector<std::pair<model::StateWords, model::Label>> out;
  void operator()(const std::uint64_t* w, model::Label label) override {
    model::StateWords s{};
    std::copy(w, w + words, s.begin());
    out.emplace_back(s, label);
  }
};

std::string describe_key(const Values& k) {
  std::string out;
  for (std::int64_t v : k) out += (out.empty() ? "" : " ") + std::to_string(v);
  return out;
}

}  // namespace

}  // namespace detail

Export export_promela(const checker::ProtocolSystem& system, const ExportDef& def) {
  using namespace detail;
  const model::AbstractModel& m = system.model();
  const properties::Evaluator& eval = system.evaluator();
  if (m.sites().empty()) throw ExportError("the shape has no site to recruit at: nothing to export");
  if (m.sites().size() > 255) throw ExportError("more than 255 sites: beyond the export's site variables");
  const Footprint fp(m);
  const properties::PropertyMask safety = def.properties & ~properties::bit(properties::PropertyId::NoDeadlock);

  Table table;
  // Per site: key -> its steps (indices into table.entries, sorted by effect).
  std::vector<std::map<Values, std::vector<std::size_t>>> by_key(m.sites().size());

  std::vector<model::StateWords> states;
  std::unordered_map<model::StateWords, std::uint32_t, WordsHash> index;
  model::StateWords init{};
  m.initial_state(init.data());
  states.push_back(init);
  index.emplace(init, 0);
  Collect collect;
  collect.words = m.words();
  Decoded d;
  Decoded next;
  m.decode(init.data(), d);
  table.initial_violations = eval.state_violations(d, m.open_sites(d), safety) & safety;
  for (int s = 0; s < static_cast<int>(m.sites().size()); ++s) table.initial_sites.push_back(d.site_code[static_cast<std::size_t>(s)]);
  table.initial = fp.key(d, 0);

  for (std::size_t i = 0; i < states.size(); ++i) {
    m.decode(states[i].data(), d);
    const std::uint64_t open = m.open_sites(d);
    collect.out.clear();
    m.successors(d, open, collect);
    table.transitions += collect.out.size();
    if (collect.out.empty() && (m.complete(d) || m.off_target(d))) {
      ++table.final_states;  // the run's end: the Promela model's RUN guard is false here
      continue;
    }
    if (collect.out.empty()) ++table.deadlocks;
    // The steps of this state, per site, as (effect, label).
    std::vector<std::map<Values, std::pair<std::uint64_t, std::uint8_t>>> here(m.sites().size());
    for (const auto& [words, label] : collect.out) {
      auto [it, fresh] = index.try_emplace(words, static_cast<std::uint32_t>(states.size()));
      if (fresh) {
        if (states.size() >= def.max_states) {
          throw ExportError(fmt::format("the instance has more than {} states; the export tabulates every one "
                                        "(raise --max-states, or export a smaller instance)",
                                        def.max_states));
        }
        states.push_back(words);
      }
      m.decode(words.data(), next);
      const properties::PropertyMask step_bits = eval.step_violations(d, open, label) & safety;
      const properties::PropertyMask state_bits = eval.state_violations(next, m.open_sites(next), safety) & safety;
      const int s = label.site;
      const std::uint8_t ends = (m.complete(next) || m.off_target(next)) ? 2 : 1;
      auto [at, added] = here[static_cast<std::size_t>(s)].try_emplace(fp.effect(d, next, s, step_bits, state_bits), label.pack(), ends);
      if (!added) at->second.second |= ends;
    }
    for (int s = 0; s < static_cast<int>(m.sites().size()); ++s) {
      const auto& mine = here[static_cast<std::size_t>(s)];
      Values key = fp.key(d, s);
      auto [it, fresh] = by_key[static_cast<std::size_t>(s)].try_emplace(key);
      if (fresh) {
        for (const auto& [effect, seen] : mine) {
          it->second.push_back(table.entries.size());
          table.entries.push_back(Entry{s, key, effect, seen.first, seen.second});
        }
        continue;
      }
      bool same = it->second.size() == mine.size();
      auto e = mine.begin();
      for (std::size_t k = 0; same && k < it->second.size(); ++k, ++e) {
        Entry& entry = table.entries[it->second[k]];
        same = entry.effect == e->first;
        entry.ends |= e->second.second;
      }
      if (!same) {
        throw ExportError(fmt::format("the footprint of site {} does not determine its steps: two states with the "
                                      "footprint [{}] have {} and {} steps there, not the same ones",
                                      s, describe_key(key), it->second.size(), mine.size()));
      }
    }
  }
  table.states = states.size();
  for (const Entry& e : table.entries) {
    for (int i = 0; i < fp.slots(); ++i) {
      table.max_free_code = std::max<int>(table.max_free_code, static_cast<int>(e.key[fp.sites(e.site).size() + static_cast<std::size_t>(i)]));
    }
  }
  Export out;
  out.promela = emit_promela(m, fp, table, def);
  out.map_json = emit_map(table, def);
  out.states = table.states;
  out.transitions = table.transitions;
  out.entries = table.entries.size();
  return out;
}

}  // namespace morphcheck::promela
