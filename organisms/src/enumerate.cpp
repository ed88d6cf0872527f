#include "morphcheck/organisms/enumerate.hpp"

#include <stdexcept>

#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::organisms {

std::uint64_t tree_count(std::size_t robots) {
  if (robots == 0) return 0;
  // t[k] counts subtrees of k nodes (t[0] = 1, the empty slot); a tree of k
  // nodes is a root with back, left and right subtrees of a + b + c = k - 1.
  // Summing products stays exact in 64 bits; beyond that we refuse.
  std::vector<std::uint64_t> t(robots + 1, 0);
  t[0] = 1;
  for (std::size_t k = 1; k <= robots; ++k) {
    std::uint64_t sum = 0;
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = 0; a + b < k; ++b) {
        const std::size_t c = k - 1 - a - b;
        std::uint64_t ab = 0;
        std::uint64_t abc = 0;
        if (__builtin_mul_overflow(t[a], t[b], &ab) || __builtin_mul_overflow(ab, t[c], &abc) ||
            __builtin_add_overflow(sum, abc, &sum)) {
          throw std::overflow_error("tree_count: the count does not fit 64 bits");
        }
      }
    }
    t[k] = sum;
  }
  return t[robots];
}

namespace {

// Depth-first generation of the sequence text, one symbol at a time. Trying
// B, L, R before '0' at every position yields the lexicographic order with
// B < L < R < 0; each tree has exactly one canonical sequence, so each is
// produced exactly once.
class Generator {
 public:
  Generator(std::size_t robots, const std::function<bool(std::string_view)>& visit)
      : remaining_(robots - 1), visit_(visit) {
    text_.reserve(2 * remaining_);
    last_side_.reserve(robots);
    last_side_.push_back(-1);  // the seed, no child yet
  }

  std::uint64_t run() {
    step();
    return visited_;
  }

 private:
  // Some node on the open path can still take a child (its last child side
  // is not yet R), so the remaining robots can be placed.
  bool can_place_more() const {
    for (int s : last_side_) if (s < 2) return true;
    return false;
  }

  void step() {
    if (stopped_) return;
    if (remaining_ == 0 && last_side_.size() == 1) {
      ++visited_;
      if (!visit_(text_)) stopped_ = true;
      return;
    }
    if (remaining_ > 0) {
      for (int s = last_side_.back() + 1; s < kSideCount && !stopped_; ++s) {
        const int saved = last_side_.back();
        last_side_.back() = s;
        last_side_.push_back(-1);
        text_.push_back(side_symbol(static_cast<Side>(s)));
        --remaining_;
        step();
        ++remaining_;
        text_.pop_back();
        last_side_.pop_back();
        last_side_.back() = saved;
      }
    }
    if (last_side_.size() > 1 && !stopped_) {
      const int closed = last_side_.back();
      last_side_.pop_back();
      // Closing is a dead end when robots are left but no open node can
      // take another child.
      if (remaining_ == 0 || can_place_more()) {
        text_.push_back('0');
        step();
        text_.pop_back();
      }
      last_side_.push_back(closed);
    }
  }

  std::size_t remaining_;
  const std::function<bool(std::string_view)>& visit_;
  std::string text_;
  std::vector<int> last_side_;  // per open node: the last child side used, -1 none
  std::uint64_t visited_ = 0;
  bool stopped_ = false;
};

}  // namespace

std::uint64_t for_each_sequence(std::size_t robots, const std::function<bool(std::string_view)>& visit) {
  if (robots == 0) throw std::invalid_argument("for_each_sequence: a tree has at least one robot");
  if (robots > kMaxRobots) throw std::invalid_argument("for_each_sequence: more robots than kMaxRobots");
  return Generator(robots, visit).run();
}

std::uint64_t for_each_tree(std::size_t robots,
                            const std::function<bool(const Tree&, std::string_view)>& visit) {
  return for_each_sequence(robots, [&](std::string_view text) { return visit(parse_sequence(text), text); });
}

std::vector<std::string> all_sequences(std::size_t robots) {
  std::vector<std::string> out;
  for_each_sequence(robots, [&](std::string_view text) {
    out.emplace_back(text);
    return true;
  });
  return out;
}

}  // namespace morphcheck::organisms
