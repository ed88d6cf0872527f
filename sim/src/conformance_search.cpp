// Breadth first over the abstract model's successors, level by level, until
// a level holds states that show the observation: the shortest explanation
// of a change, and every state it may have left the model in (the messages
// in flight and the other parts physics does not show differ between them).

#include "conformance_search.hpp"

#include <unordered_map>

#include "morphcheck/model/describe.hpp"
#include "morphcheck/model/model_limitation.hpp"

namespace morphcheck::sim::conformance {

namespace {

struct WordsHash {
  std::size_t operator()(const model::StateWords& w) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::uint64_t x : w) h = (h ^ x) * 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

struct Node {
  model::StateWords words{};
  int parent = -1;
  std::uint64_t label = 0;
};

class Collect final : public model::SuccessorSink {
 public:
  explicit Collect(std::vector<std::pair<model::StateWords, std::uint64_t>>& out, int words) : out_(out), words_(words) {}
  void operator()(const std::uint64_t* w, model::Label label) override {
    model::StateWords s{};
    std::copy(w, w + words_, s.begin());
    out_.emplace_back(s, label.pack());
  }

 private:
  std::vector<std::pair<model::StateWords, std::uint64_t>>& out_;
  int words_;
};

}  // namespace

SearchResult search(const model::AbstractModel& m, const std::vector<model::StateWords>& from, const Observation& o,
                    const SearchLimits& limits) {
  SearchResult r;
  const std::vector<KeyCount> counts = key_counts(o);
  std::vector<Node> nodes;
  std::unordered_map<model::StateWords, int, WordsHash> seen;
  for (const model::StateWords& w : from) {
    if (seen.emplace(w, static_cast<int>(nodes.size())).second) nodes.push_back({w, -1, 0});
  }
  auto actor_of = [&](const model::Label& l) -> const model::FreeRobot* {
    return model::taken_by_free_robot(l) ? &m.free_robot(l.actor) : nullptr;
  };
  std::size_t level_begin = 0;
  std::vector<std::pair<model::StateWords, std::uint64_t>> succ;
  model::Decoded d;
  for (int depth = 1; depth <= limits.max_steps; ++depth) {
    const std::size_t level_end = nodes.size();
    std::vector<int> hits;
    for (std::size_t i = level_begin; i < level_end; ++i) {
      succ.clear();
      m.decode(nodes[i].words.data(), d);
      Collect sink(succ, m.words());
      try {
        m.successors(d, m.open_sites(d), sink);
      } catch (const model::ModelLimitation& e) {
        r.limitation = e.what();
        continue;
      }
      for (const auto& [w, packed] : succ) {
        const model::Label label = model::Label::unpack(packed);
        if (limits.omit && limits.omit(label)) continue;
        if (depth == 1 && limits.offered) limits.offered->insert(packed);
        auto [it, fresh] = seen.emplace(w, static_cast<int>(nodes.size()));
        if (!fresh) continue;
        nodes.push_back({w, static_cast<int>(i), packed});
        model::Decoded e;
        m.decode(w.data(), e);
        if (matches(m, e, o, counts)) hits.push_back(static_cast<int>(nodes.size() - 1));
      }
    }
    if (!hits.empty()) {
      for (int h : hits) r.matched.push_back(nodes[static_cast<std::size_t>(h)].words);
      for (int n = hits.front(); nodes[static_cast<std::size_t>(n)].parent >= 0; n = nodes[static_cast<std::size_t>(n)].parent) {
        const model::Label label = model::Label::unpack(nodes[static_cast<std::size_t>(n)].label);
        // The actor's record is looked up in the state the step left from.
        r.witness.emplace(r.witness.begin(), label, actor_of(label));
      }
      return r;
    }
    if (nodes.size() > limits.max_states) {
      r.gave_up = true;
      return r;
    }
    level_begin = level_end;
  }
  return r;
}

}  // namespace morphcheck::sim::conformance
