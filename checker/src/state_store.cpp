#include "morphcheck/checker/state_store.hpp"

#include "morphcheck/checker/transition_system.hpp"

#include <xxhash.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "compact_table.hpp"
#include "leaf_table.hpp"
#include "state_key.hpp"

namespace morphcheck::checker {

using detail::BitMixer;
using detail::CompactTable;
using detail::LeafTable;
using detail::StateKey;

namespace {
constexpr std::size_t kInitialCapacity = 64;
// Plain layout: grow once three quarters are used, by half (load 1/2 to
// 3/4: probes short, slots well used) or, in the automatic layout, by
// doubling: its plain tables are the small ones (a shard changes to compact
// before its share is passed), where moving each state fewer times is worth
// more than the memory (load 3/8 to 3/4).
// (in integers: the test runs before every insert)
constexpr std::size_t kMaxLoadNum = 3;
constexpr std::size_t kMaxLoadDen = 4;
// Tree compression: ids start this wide, and widen by kWiden bits at a time
// (each widening rebuilds the shard's pair table; two bits at a time keeps
// the rebuilds few and wastes at most a bit or so per id).
constexpr int kInitialIdBits = 6;
constexpr int kWiden = 2;
constexpr int kMaxIdBits = 32;

bool plain_full(std::size_t count, std::size_t capacity) { return (count + 1) * kMaxLoadDen > kMaxLoadNum * capacity; }
std::size_t plain_grown(std::size_t capacity, bool doubling) { return doubling ? 2 * capacity : capacity + capacity / 2; }
}  // namespace

struct StateStore::Shard {
  // plain
  std::vector<std::uint64_t> slots;  // capacity * words
  std::size_t capacity = 0;
  std::size_t count = 0;
  // compact: one word, the state's mixed bits below the shard's; longer,
  // the mixed pair of the halves' ids
  std::optional<CompactTable> table;
  // compact, longer states
  std::optional<LeafTable> left;
  std::optional<LeafTable> right;
  int left_bits = 0;
  int right_bits = 0;
  std::optional<BitMixer> pair_mix;
};

namespace {

int left_words(int words) { return words / 2; }
int right_words(int words) { return words - words / 2; }

// What the store is told of a state's bits: 63 a word unless said.
std::vector<int> usable_bits(int words, std::vector<int> word_bits) {
  if (word_bits.empty()) word_bits.assign(static_cast<std::size_t>(words), 63);
  if (word_bits.size() != static_cast<std::size_t>(words)) throw std::logic_error("StateStore: one width per word");
  for (int& b : word_bits) b = std::clamp(b, 1, 63);
  return word_bits;
}
}  // namespace

std::vector<int> word_bits_of(const TransitionSystem& system) {
  std::vector<int> bits;
  for (int i = 0; i < system.words(); ++i) bits.push_back(system.word_bits(i));
  return bits;
}

StateStore::StateStore(int words, StoreKind kind, std::vector<int> word_bits, std::size_t plain_bytes_limit)
    : words_(words), kind_(kind), plain_shard_limit_(plain_bytes_limit / kShards), shards_(kShards) {
  if (words < 1) throw std::logic_error("StateStore: a state has at least one word");
  static_assert(StateKey::kShardBits == kShardBits);
  const std::vector<int> bits = usable_bits(words, std::move(word_bits));
  // A short state is keyed by the bijective mix in both layouts, so that a
  // shard can change layout without moving to another shard.
  const bool short_state = StateKey::bits_for(bits) > 0;
  if (kind_ == StoreKind::automatic && !short_state) kind_ = StoreKind::plain;
  if (short_state && kind_ != StoreKind::plain) key_ = std::make_unique<const StateKey>(bits);
  for (Shard& s : shards_) {
    if (kind_ != StoreKind::compact) {
      s.capacity = kInitialCapacity;
      s.slots.assign(s.capacity * static_cast<std::size_t>(words_), 0);
    } else if (key_) {
      s.table.emplace(key_->rest_bits());
    } else {
      s.left.emplace(left_words(words_));
      s.right.emplace(right_words(words_));
      s.left_bits = kInitialIdBits;
      s.right_bits = kInitialIdBits;
      s.pair_mix.emplace(s.left_bits + s.right_bits);
      s.table.emplace(s.left_bits + s.right_bits);
    }
  }
}

StateStore::~StateStore() = default;

std::uint64_t StateStore::hash(const std::uint64_t* state, int words) {
  return XXH3_64bits(state, sizeof(std::uint64_t) * static_cast<std::size_t>(words));
}

std::uint64_t StateStore::key_hash(const std::uint64_t* state) const {
  if (key_) return words_ == 1 ? key_->hash_of_word(state[0]) : key_->hash(key_->of(state));
  return hash(state, words_);
}

std::uint64_t StateStore::compact_value(std::uint64_t key_hash, const std::uint64_t* state) const {
  // A key of at most 64 bits is all in its hash; a longer one is mixed again.
  return key_->rest_in_hash() ? key_->rest_from_hash(key_hash) : key_->rest(key_->of(state));
}

namespace {

std::uint64_t pair_key(std::uint32_t left, std::uint32_t right, int left_bits) {
  return static_cast<std::uint64_t>(left) | (static_cast<std::uint64_t>(right) << left_bits);
}

}  // namespace

// ---- tree compression: growth -------------------------------------------

namespace {

struct TreeGrowth {
  int left_bits;
  int right_bits;
  bool rebuild;  // the pair table is rebuilt (wider ids or more room)
};

template <class S>
TreeGrowth tree_growth(const S& s) {
  TreeGrowth g{s.left_bits, s.right_bits, false};
  auto widen = [&](std::size_t ids, int& bits) {
    if (ids < (std::size_t{1} << bits)) return;
    if (bits + kWiden > kMaxIdBits) throw std::length_error("a visited-set shard passed 2^32 distinct state halves");
    bits += kWiden;
    g.rebuild = true;
  };
  widen(s.left->size(), g.left_bits);
  widen(s.right->size(), g.right_bits);
  if (s.table->full()) g.rebuild = true;
  return g;
}

template <class S>
bool tree_needs_growth(const S& s) {
  return s.left->full() || s.right->full() || tree_growth(s).rebuild;
}

template <class S>
std::size_t tree_grown_bytes(const S& s) {
  const TreeGrowth g = tree_growth(s);
  std::size_t n = (s.left->full() ? s.left->grown_bytes() : s.left->bytes()) +
                  (s.right->full() ? s.right->grown_bytes() : s.right->bytes());
  if (!g.rebuild) return n + s.table->bytes();
  const std::size_t capacity = s.table->full() ? CompactTable::grown(s.table->capacity()) : s.table->capacity();
  return n + CompactTable::bytes_for(g.left_bits + g.right_bits, capacity);
}

template <class S>
void tree_grow(S& s) {
  if (s.left->full()) s.left->grow();
  if (s.right->full()) s.right->grow();
  const TreeGrowth g = tree_growth(s);
  if (!g.rebuild) return;
  const std::size_t capacity = s.table->full() ? CompactTable::grown(s.table->capacity()) : s.table->capacity();
  CompactTable wider(g.left_bits + g.right_bits, capacity);
  const BitMixer& old_mix = *s.pair_mix;
  const BitMixer new_mix(g.left_bits + g.right_bits);
  const std::uint64_t left_mask = (std::uint64_t{1} << s.left_bits) - 1;
  s.table->for_each([&](std::uint64_t v) {
    const std::uint64_t key = old_mix.unmix(v);
    wider.insert(new_mix.mix(pair_key(static_cast<std::uint32_t>(key & left_mask),
                                      static_cast<std::uint32_t>(key >> s.left_bits), g.left_bits)));
  });
  s.table.emplace(std::move(wider));
  s.pair_mix.emplace(new_mix);
  s.left_bits = g.left_bits;
  s.right_bits = g.right_bits;
}

}  // namespace

// ---- plain layout ---------------------------------------------------------

namespace {

template <class S>
std::size_t plain_slot(const S& s, std::uint64_t hash) {
  // The shard took the top bits; map the rest onto [0, capacity).
  const std::uint64_t rest = hash << StateStore::kShardBits;
  __extension__ using Wide = unsigned __int128;
  return static_cast<std::size_t>((static_cast<Wide>(rest) * s.capacity) >> 64);
}

constexpr std::uint64_t kMarker = std::uint64_t{1} << 63;

bool plain_equal(const std::uint64_t* slot, const std::uint64_t* state, std::size_t w) {
  for (std::size_t i = 0; i + 1 < w; ++i) if (slot[i] != state[i]) return false;
  return slot[w - 1] == (state[w - 1] | kMarker);
}

// `key(plain_state)` is the hash the slot is chosen by: XXH3, or for
// one-word states the mix (StateStore::key_hash).
template <class S, class Key>
void plain_grow(S& s, int words, std::size_t capacity, Key key) {
  S bigger;
  bigger.capacity = capacity;
  const auto w = static_cast<std::size_t>(words);
  bigger.slots.assign(bigger.capacity * w, 0);
  std::vector<std::uint64_t> plain(w);
  for (std::size_t i = 0; i < s.capacity; ++i) {
    const std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & kMarker) == 0) continue;
    std::copy(slot, slot + w, plain.begin());
    plain[w - 1] &= ~kMarker;
    std::size_t j = plain_slot(bigger, key(plain.data()));
    while ((bigger.slots[j * w + w - 1] & kMarker) != 0) {
      if (++j == bigger.capacity) j = 0;
    }
    std::copy(slot, slot + w, &bigger.slots[j * w]);
  }
  s.slots = std::move(bigger.slots);
  s.capacity = bigger.capacity;
}

// The capacity a one-word shard's compact table gets when the shard leaves
// the plain layout with `count` states: load 3/4, room to grow before the
// table's 85%.
std::size_t switched_capacity(std::size_t count) { return std::max(CompactTable::kInitialCapacity, (count + 1) * 4 / 3); }

}  // namespace

// ---- automatic: plain, then compact -----------------------------------------

bool StateStore::switches_at_growth(const Shard& s) const {
  return kind_ == StoreKind::automatic &&
         plain_grown(s.capacity, true) * static_cast<std::size_t>(words_) * sizeof(std::uint64_t) > plain_shard_limit_;
}

void StateStore::switch_to_compact(Shard& s) const {
  // The values in order, so that each insert lands at the end of its home's
  // run (nothing to shift).
  std::vector<std::uint64_t> rests;
  rests.reserve(s.count);
  const auto w = static_cast<std::size_t>(words_);
  std::vector<std::uint64_t> state(w);
  for (std::size_t i = 0; i < s.capacity; ++i) {
    const std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & kMarker) == 0) continue;
    std::copy(slot, slot + w, state.begin());
    state[w - 1] &= ~kMarker;
    rests.push_back(key_->rest(key_->of(state.data())));
  }
  std::sort(rests.begin(), rests.end());
  CompactTable table(key_->rest_bits(), switched_capacity(s.count));
  for (std::uint64_t v : rests) table.insert(v);
  s.table.emplace(std::move(table));
  std::vector<std::uint64_t>().swap(s.slots);
  s.capacity = 0;
  s.count = 0;
}

// ---- the interface ----------------------------------------------------------

bool StateStore::insert(int shard, std::uint64_t hash, const std::uint64_t* state) {
  Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (s.table) {
    if (key_) return s.table->insert(compact_value(hash, state));
    if (tree_needs_growth(s)) tree_grow(s);
    const int lw = left_words(words_);
    const std::uint32_t l = s.left->intern(state, LeafTable::hash(state, static_cast<std::size_t>(lw)));
    const std::uint32_t r = s.right->intern(state + lw, LeafTable::hash(state + lw, static_cast<std::size_t>(words_ - lw)));
    return s.table->insert(s.pair_mix->mix(pair_key(l, r, s.left_bits)));
  }
  if (plain_full(s.count, s.capacity)) {
    if (switches_at_growth(s)) {
      switch_to_compact(s);
      return s.table->insert(compact_value(hash, state));
    }
    plain_grow(s, words_, plain_grown(s.capacity, kind_ == StoreKind::automatic),
               [this](const std::uint64_t* p) { return key_hash(p); });
  }
  const auto w = static_cast<std::size_t>(words_);
  std::size_t i = plain_slot(s, hash);
  for (;;) {
    std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & kMarker) == 0) {
      std::copy(state, state + w, slot);
      slot[w - 1] |= kMarker;
      ++s.count;
      return true;
    }
    if (plain_equal(slot, state, w)) return false;
    if (++i == s.capacity) i = 0;
  }
}

void StateStore::prefetch(int shard, std::uint64_t hash, const std::uint64_t* state) const {
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (!s.table) {
    __builtin_prefetch(&s.slots[plain_slot(s, hash) * static_cast<std::size_t>(words_)]);
  } else if (key_) {
    s.table->prefetch(compact_value(hash, state));
  } else {
    // The pair's slot depends on the ids: only the halves' index slots are known.
    const int lw = left_words(words_);
    s.left->prefetch(LeafTable::hash(state, static_cast<std::size_t>(lw)));
    s.right->prefetch(LeafTable::hash(state + lw, static_cast<std::size_t>(words_ - lw)));
  }
}

namespace {
template <class S>
std::size_t positions_of(const S& s) { return s.table ? s.table->positions() : s.capacity; }
}  // namespace

std::int64_t StateStore::find(const std::uint64_t* state) const {
  const std::uint64_t h = key_hash(state);
  const int shard = shard_of(h);
  std::size_t base = 0;
  for (int k = 0; k < shard; ++k) base += positions_of(shards_[static_cast<std::size_t>(k)]);
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (s.table) {
    std::int64_t at = -1;
    if (key_) {
      at = s.table->find(compact_value(h, state));
    } else {
      const int lw = left_words(words_);
      const std::int64_t l = s.left->find(state, LeafTable::hash(state, static_cast<std::size_t>(lw)));
      const std::int64_t r = s.right->find(state + lw, LeafTable::hash(state + lw, static_cast<std::size_t>(words_ - lw)));
      if (l < 0 || r < 0) return -1;
      at = s.table->find(s.pair_mix->mix(pair_key(static_cast<std::uint32_t>(l), static_cast<std::uint32_t>(r), s.left_bits)));
    }
    return at < 0 ? -1 : static_cast<std::int64_t>(base) + at;
  }
  const auto w = static_cast<std::size_t>(words_);
  std::size_t i = plain_slot(s, h);
  for (;;) {
    const std::uint64_t* slot = &s.slots[i * w];
    if ((slot[w - 1] & kMarker) == 0) return -1;
    if (plain_equal(slot, state, w)) return static_cast<std::int64_t>(base + i);
    if (++i == s.capacity) i = 0;
  }
}

std::size_t StateStore::total_slots() const {
  std::size_t n = 0;
  for (const Shard& s : shards_) n += positions_of(s);
  return n;
}

std::size_t StateStore::size() const {
  std::size_t n = 0;
  for (const Shard& s : shards_) n += s.table ? s.table->size() : s.count;
  return n;
}

int StateStore::key_bits() const { return key_ ? key_->bits() : 0; }

int StateStore::compact_shards() const {
  int n = 0;
  for (const Shard& s : shards_) n += s.table ? 1 : 0;
  return n;
}

std::size_t StateStore::bytes() const {
  std::size_t n = 0;
  for (int k = 0; k < kShards; ++k) n += shard_bytes(k);
  return n;
}

std::size_t StateStore::shard_bytes(int shard) const {
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (!s.table) return s.slots.capacity() * sizeof(std::uint64_t);
  if (key_) return s.table->bytes();
  return s.table->bytes() + s.left->bytes() + s.right->bytes();
}

std::size_t StateStore::growth_bytes(int shard) const {
  const Shard& s = shards_[static_cast<std::size_t>(shard)];
  if (!s.table) {
    if (!plain_full(s.count, s.capacity)) return 0;
    if (switches_at_growth(s)) return CompactTable::bytes_for(key_->rest_bits(), switched_capacity(s.count));
    return plain_grown(s.capacity, kind_ == StoreKind::automatic) * static_cast<std::size_t>(words_) * sizeof(std::uint64_t);
  }
  if (key_) return s.table->full() ? s.table->grown_bytes() : 0;
  return tree_needs_growth(s) ? tree_grown_bytes(s) : 0;
}

}  // namespace morphcheck::checker
