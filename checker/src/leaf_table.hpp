#pragma once
// One half of a multi-word state, interned: each distinct value gets the
// next dense id (0, 1, 2, ...), which the compact visited set stores in its
// place (tree compression, as in LTSmin: a state of two halves becomes one
// small pair of ids). The values live once, in order, in `values`; an
// open-addressing index of ids finds them.

#include <xxhash.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace morphcheck::checker::detail {

class LeafTable {
 public:
  explicit LeafTable(int words) : words_(static_cast<std::size_t>(words)) {
    values_.reserve(kInitialValues * words_);
    index_.assign(kInitialSlots, 0);
  }

  std::size_t size() const { return count_; }
  std::size_t bytes() const { return values_.capacity() * sizeof(std::uint64_t) + index_.capacity() * sizeof(std::uint32_t); }
  /// The next intern may grow a buffer first (grow() does it now).
  bool full() const { return values_full() || index_full(); }
  std::size_t grown_bytes() const {
    const std::size_t values = values_full() ? 2 * values_.capacity() : values_.capacity();
    const std::size_t slots = index_full() ? 2 * index_.size() : index_.size();
    return values * sizeof(std::uint64_t) + slots * sizeof(std::uint32_t);
  }
  void grow() {
    if (values_full()) values_.reserve(2 * values_.capacity());
    if (index_full()) rehash(2 * index_.size());
  }

  static std::uint64_t hash(const std::uint64_t* value, std::size_t words) {
    return XXH3_64bits(value, words * sizeof(std::uint64_t));
  }
  void prefetch(std::uint64_t h) const { __builtin_prefetch(&index_[home(h)]); }

  /// The id of the value, adding it if new (call grow() first when full()).
  std::uint32_t intern(const std::uint64_t* value, std::uint64_t h) {
    std::size_t i = home(h);
    for (;; i = (i + 1) & (index_.size() - 1)) {
      const std::uint32_t slot = index_[i];
      if (slot == 0) break;
      if (same(slot - 1, value)) return slot - 1;
    }
    if (count_ >= kMaxIds) throw std::length_error("a visited-set shard passed 2^32 distinct state halves");
    if (full()) {  // only when the caller did not grow first
      grow();
      i = free_slot(h);
    }
    const auto id = static_cast<std::uint32_t>(count_++);
    values_.insert(values_.end(), value, value + words_);
    index_[i] = id + 1;
    return id;
  }
  /// The id of the value, or -1.
  std::int64_t find(const std::uint64_t* value, std::uint64_t h) const {
    for (std::size_t i = home(h);; i = (i + 1) & (index_.size() - 1)) {
      const std::uint32_t slot = index_[i];
      if (slot == 0) return -1;
      if (same(slot - 1, value)) return slot - 1;
    }
  }

 private:
  static constexpr std::size_t kInitialValues = 64;
  static constexpr std::size_t kInitialSlots = 128;
  static constexpr std::size_t kMaxIds = 0xffffffffu;

  bool values_full() const { return values_.size() + words_ > values_.capacity(); }
  bool index_full() const { return (count_ + 1) * 4 > index_.size() * 3; }
  std::size_t home(std::uint64_t h) const { return static_cast<std::size_t>(h >> 32) & (index_.size() - 1); }
  bool same(std::uint32_t id, const std::uint64_t* value) const {
    return std::equal(value, value + words_, values_.begin() + static_cast<std::ptrdiff_t>(id * words_));
  }
  std::size_t free_slot(std::uint64_t h) const {
    std::size_t i = home(h);
    while (index_[i] != 0) i = (i + 1) & (index_.size() - 1);
    return i;
  }
  void rehash(std::size_t slots) {
    index_.assign(slots, 0);
    for (std::size_t id = 0; id < count_; ++id) {
      const std::size_t i = free_slot(hash(&values_[id * words_], words_));
      index_[i] = static_cast<std::uint32_t>(id + 1);
    }
  }

  std::size_t words_;
  std::size_t count_ = 0;
  std::vector<std::uint64_t> values_;  // count * words, in order of ids
  std::vector<std::uint32_t> index_;   // id + 1, or 0 for empty; a power of two
};

}  // namespace morphcheck::checker::detail
