#include "morphcheck/checker/state_store.hpp"

#include <xxhash.h>

#include <algorithm>

namespace morphcheck::checker {

namespace {
constexpr std::size_t kInitialCapacity = 64;
// Grow by half once three quarters are used: the load then stays between
// 1/2 and 3/4, which keeps probes short and slots well used.
constexpr double kMaxLoad = 0.75;
}  // namespace

StateStore::StateStore(int words)
    : words_(words), marker_(std::uint64_t{1} << 63), shards_(kShards) {
  for (Shard& s : shards_) {
    s.capacity = kInitialCapacity;
    s.slots.assign(s.capacity * static_cast<std::size_t>(words_), 0);
  }
}

std::uint64_t StateStore::hash(const std::uint64_t* state, int words) {
  return XXH3_64bits(state, sizeof(std::uint64_t) * static_cast<std::size_t>(words));
}

std::size_t StateStore::slot_of(const Shard& s, std::uint64_t hash) const {
  // The shard took the top bits; map the rest onto [0, capacity).
  const std::uint64_t rest = hash << kShardBits;
  __extension__ using Wide = unsigned __int128;
  return static_cast<std::size_t>((static_cast<Wide>(rest) * s.capacity) >> 64);
}

bool StateStore::equal(const std::uint64_t* slot, const std::uint64_t* state) const {
  for (int w = 0; w < words_ - 1; ++w) if (slot[w] != state[w]) return false;
  return slot[words_ - 1] == (state[words_ - 1] | marker_);
}

namespace {
bool full(std::size_t count, std::size_t capacity) {
  return static_cast<double>(count + 1) > kMaxLoad * static_cast<double>(capacity);
}
std::size_t grown(std::size_t capacity) { return capacity + capacity / 2; }
}  // namespace

std::size_t StateStore::growth_bytes(int shard) const {
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (!full(s.count, s.capacity)) return 0;
  return grown(s.capacity) * static_cast<std::size_t>(words_) * sizeof(std::uint64_t);
}

bool StateStore::insert(int shard, std::uint64_t hash, const std::uint64_t* state) {
  Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (full(s.count, s.capacity)) grow(s);
  const auto w = static_cast<std::size_t>(words_);
  std::size_t i = slot_of(s, hash);
  for (;;) {
    std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & marker_) == 0) {
      std::copy(state, state + w, slot);
      slot[w - 1] |= marker_;
      ++s.count;
      return true;
    }
    if (equal(slot, state)) return false;
    if (++i == s.capacity) i = 0;
  }
}

void StateStore::grow(Shard& s) {
  Shard bigger;
  bigger.capacity = grown(s.capacity);
  const auto w = static_cast<std::size_t>(words_);
  bigger.slots.assign(bigger.capacity * w, 0);
  std::vector<std::uint64_t> plain(w);
  for (std::size_t i = 0; i < s.capacity; ++i) {
    const std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & marker_) == 0) continue;
    std::copy(slot, slot + w, plain.begin());
    plain[w - 1] &= ~marker_;
    std::size_t j = slot_of(bigger, hash(plain.data(), words_));
    while ((bigger.slots[j * w + w - 1] & marker_) != 0) {
      if (++j == bigger.capacity) j = 0;
    }
    std::copy(slot, slot + w, &bigger.slots[j * w]);
  }
  bigger.count = s.count;
  s = std::move(bigger);
}

std::int64_t StateStore::find(const std::uint64_t* state) const {
  const std::uint64_t h = hash(state, words_);
  const int shard = shard_of(h);
  std::size_t base = 0;
  for (int k = 0; k < shard; ++k) base += shards_[static_cast<std::size_t>(k)].capacity;
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  const auto w = static_cast<std::size_t>(words_);
  std::size_t i = slot_of(s, h);
  for (;;) {
    const std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & marker_) == 0) return -1;
    if (equal(slot, state)) return static_cast<std::int64_t>(base + i);
    if (++i == s.capacity) i = 0;
  }
}

std::size_t StateStore::total_slots() const {
  std::size_t n = 0;
  for (const Shard& s : shards_) n += s.capacity;
  return n;
}

std::size_t StateStore::size() const {
  std::size_t n = 0;
  for (const Shard& s : shards_) n += s.count;
  return n;
}

std::size_t StateStore::bytes() const {
  std::size_t n = 0;
  for (const Shard& s : shards_) n += s.slots.capacity() * sizeof(std::uint64_t);
  return n;
}

}  // namespace morphcheck::checker
