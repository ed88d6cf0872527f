// Breadth first over the abstract model's successors, level by level, until
// a level holds states that show the observation: the shortest explanation
// of a change, and every state it may have left the model in (the messages
// in flight and the other parts physics does not show differ between them).
// Levels are kept, so that the next change, if this one is not explained,
// is looked for among the same states without computing them again.

#include "conformance_search.hpp"

#include "morphcheck/model/describe.hpp"
#include "morphcheck/model/model_limitation.hpp"

namespace morphcheck::sim::conformance {

namespace {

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

std::size_t Explorer::WordsHash::operator()(const model::StateWords& w) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint64_t x : w) h = (h ^ x) * 0xBF58476D1CE4E5B9ull;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

Explorer::Explorer(const model::AbstractModel& m, const std::vector<model::StateWords>& from, SearchLimits limits)
    : m_(m), limits_(std::move(limits)) {
  level_start_.push_back(0);
  for (const model::StateWords& w : from) {
    if (seen_.emplace(w, static_cast<int>(nodes_.size())).second) nodes_.push_back({w, -1, 0});
  }
  level_start_.push_back(nodes_.size());
}

bool Explorer::expand() {
  if (nodes_.size() > limits_.max_states) {
    gave_up_ = true;
    return false;
  }
  const bool first = level_start_.size() == 2;
  const std::size_t begin = level_start_[level_start_.size() - 2], end = level_start_.back();
  std::vector<std::pair<model::StateWords, std::uint64_t>> succ;
  model::Decoded d;
  for (std::size_t i = begin; i < end; ++i) {
    succ.clear();
    m_.decode(nodes_[i].words.data(), d);
    Collect sink(succ, m_.words());
    try {
      m_.successors(d, m_.open_sites(d), sink);
    } catch (const model::ModelLimitation& e) {
      limitation_ = e.what();
      continue;
    }
    for (const auto& [w, packed] : succ) {
      if (limits_.omit && limits_.omit(model::Label::unpack(packed))) continue;
      if (first && limits_.offered) limits_.offered->insert(packed);
      if (seen_.emplace(w, static_cast<int>(nodes_.size())).second) nodes_.push_back({w, static_cast<int>(i), packed});
    }
  }
  level_start_.push_back(nodes_.size());
  return true;
}

SearchResult Explorer::find(const Observation& o) {
  SearchResult r;
  const std::vector<KeyCount> counts = key_counts(o);
  model::Decoded d;
  for (int depth = 1; depth <= limits_.max_steps; ++depth) {
    if (static_cast<int>(level_start_.size()) <= depth + 1 && !expand()) break;
    std::vector<int> hits;
    for (std::size_t i = level_start_[static_cast<std::size_t>(depth)]; i < level_start_[static_cast<std::size_t>(depth) + 1]; ++i) {
      m_.decode(nodes_[i].words.data(), d);
      if (matches(m_, d, o, counts)) hits.push_back(static_cast<int>(i));
    }
    if (hits.empty()) continue;
    for (int h : hits) r.matched.push_back(nodes_[static_cast<std::size_t>(h)].words);
    for (int n = hits.front(); nodes_[static_cast<std::size_t>(n)].parent >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
      const model::Label label = model::Label::unpack(nodes_[static_cast<std::size_t>(n)].label);
      r.witness.emplace(r.witness.begin(), label, model::taken_by_free_robot(label) ? &m_.free_robot(label.actor) : nullptr);
    }
    break;
  }
  r.gave_up = gave_up_;
  r.limitation = limitation_;
  return r;
}

}  // namespace morphcheck::sim::conformance
