// The visited set against an oracle (std::unordered_set): both layouts, one
// and several words, random states and states chosen to collide (same
// shard, same home, same remainder bits), across growths, every shard; find
// gives each stored state its own index; the memory accounting's
// growth_bytes predicts the shard's size after the insert exactly; and a
// search gives the same counts and verdicts with either layout.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <unordered_set>
#include <vector>

#include "check_fixture.hpp"
#include "compact_table.hpp"
#include "morphcheck/checker/bfs.hpp"
#include "state_key.hpp"
#include "morphcheck/checker/state_store.hpp"

namespace morphcheck::testing {
namespace {

using checker::StateStore;
using checker::StoreKind;
using checker::detail::BitMixer;
using checker::detail::CompactTable;
using checker::detail::StateKey;
using checker::detail::U128;

struct VecHash {
  std::size_t operator()(const std::vector<std::uint64_t>& v) const {
    return static_cast<std::size_t>(StateStore::hash(v.data(), static_cast<int>(v.size())));
  }
};
using Oracle = std::unordered_set<std::vector<std::uint64_t>, VecHash>;

TEST(BitMixer, IsABijectionAndUnmixInvertsIt) {
  for (int bits = 8; bits <= 64; ++bits) {
    const BitMixer m(bits);
    std::mt19937_64 rng(static_cast<std::uint64_t>(bits));
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t x = rng() & m.mask();
      const std::uint64_t y = m.mix(x);
      ASSERT_LE(y, m.mask());
      ASSERT_EQ(m.unmix(y), x) << bits;
    }
  }
  const BitMixer eight(8);
  std::set<std::uint64_t> images;
  for (std::uint64_t x = 0; x < 256; ++x) images.insert(eight.mix(x));
  EXPECT_EQ(images.size(), 256u);
}

// The table alone: every insert's answer, size, and find against the oracle.
void check_table(int rest_bits, const std::vector<std::uint64_t>& values) {
  CompactTable t(rest_bits);
  std::unordered_set<std::uint64_t> oracle;
  for (std::uint64_t v : values) {
    ASSERT_EQ(t.insert(v), oracle.insert(v).second) << "value " << v;
  }
  ASSERT_EQ(t.size(), oracle.size());
  std::set<std::int64_t> positions;
  for (std::uint64_t v : oracle) {
    const std::int64_t p = t.find(v);
    ASSERT_GE(p, 0);
    ASSERT_LT(static_cast<std::size_t>(p), t.positions());
    positions.insert(p);
  }
  EXPECT_EQ(positions.size(), oracle.size()) << "two values share a position";
  std::vector<std::uint64_t> listed;
  t.for_each([&](std::uint64_t v) { listed.push_back(v); });
  // The slots hold their values in increasing order (what makes a growth
  // one merge), the stash's come after them.
  EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end() - static_cast<std::ptrdiff_t>(t.stashed())))
      << "the slots are not in order of value";
  std::sort(listed.begin(), listed.end());
  std::vector<std::uint64_t> expected(oracle.begin(), oracle.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(listed, expected) << "for_each does not rebuild the values exactly";
}

TEST(CompactTable, RandomValuesAcrossGrowthsAtManyWidths) {
  for (int bits : {1, 5, 12, 20, 33, 50, 57, 63, 64}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(bits) * 7);
    const std::uint64_t mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
    std::vector<std::uint64_t> values;
    for (int i = 0; i < 60000; ++i) values.push_back(rng() & mask);
    for (int i = 0; i < 20000; ++i) values.push_back(values[rng() % values.size()]);  // repeats
    SCOPED_TRACE(bits);
    check_table(bits, values);
  }
}

TEST(CompactTable, GrowsAsFarAsTheTargetBytesAllowAndNoFurther) {
  // Mixed 44-bit values (slots of about 30 bits at these sizes): each growth
  // takes the table to just within kTargetBytes a value, so after it the
  // table never holds more than that (the 8 bytes with room to
  // spare), and it grows by more than the minimal 1/8 (about 1/5 here).
  const BitMixer mix(44);
  CompactTable t(44);
  std::size_t growths = 0;
  std::size_t last_capacity = t.capacity();
  for (std::uint64_t i = 0; i < 100000; ++i) {
    const std::size_t expected = t.full() ? t.next_capacity() : t.capacity();
    ASSERT_TRUE(t.insert(mix.mix(i)));
    ASSERT_EQ(t.capacity(), expected);
    if (t.capacity() != last_capacity) {
      ++growths;
      if (t.size() > 1000) {
        EXPECT_LE(static_cast<double>(t.bytes()), CompactTable::kTargetBytes * static_cast<double>(t.size())) << i;
        EXPECT_GT(t.capacity(), CompactTable::grown(last_capacity)) << i;
      }
      last_capacity = t.capacity();
    }
    ASSERT_LE(static_cast<double>(t.bytes()), 8.0 * static_cast<double>(t.size()) + 1024) << i;
  }
  EXPECT_LT(growths, 45u);  // by 1/8 each time, 64 homes would take about 65 growths to this size
}

TEST(CompactTable, ValuesOfOneHomeOverflowIntoTheStashAndStayExact) {
  // Consecutive values share their home at every size (the divisor is
  // 2^57 / capacity): more of them than the displacement can reach, so
  // the overflow path (growth, then the stash) is taken.
  std::vector<std::uint64_t> values;
  for (std::uint64_t i = 0; i < 400; ++i) values.push_back((std::uint64_t{1} << 40) + i);
  for (std::uint64_t i = 0; i < 400; ++i) values.push_back((std::uint64_t{1} << 40) + i);
  // and a crowd of ordinary ones around them, across growths
  std::mt19937_64 rng(3);
  for (int i = 0; i < 5000; ++i) values.push_back(rng() >> 7);
  check_table(57, values);
}

TEST(CompactTable, SameRemaindersInDifferentHomesAreDifferentValues) {
  // Values that differ only in their home bits: their slots hold equal
  // remainders, told apart by position and displacement alone.
  CompactTable t(30);
  std::vector<std::uint64_t> values;
  const std::uint64_t step = (std::uint64_t{1} << 30) / 64;  // the divisor at 64 homes
  for (std::uint64_t home = 0; home < 64; ++home) values.push_back(home * step + 5);
  std::unordered_set<std::uint64_t> oracle;
  for (std::uint64_t v : values) ASSERT_EQ(t.insert(v), oracle.insert(v).second);
  for (std::uint64_t v : values) EXPECT_GE(t.find(v), 0);
  EXPECT_EQ(t.find(3 * step + 6), -1);
  EXPECT_EQ(t.size(), 64u);
}

std::uint64_t low_bits(int n) { return (std::uint64_t{1} << n) - 1; }

// A store against the oracle, with the memory accounting's promise checked
// on every insert.
// `stash_slack`: bytes the compact stash (values colliding past the
// displacement's reach, which a growth may place again) can move a shard's
// size from what growth_bytes predicted; 0 for inputs that do not collide.
// Returns how many shards ended in the compact layout.
int check_store(StoreKind kind, int words, const std::vector<int>& word_bits, const std::vector<std::vector<std::uint64_t>>& states,
                std::size_t stash_slack = 0, std::size_t plain_bytes = StateStore::kDefaultPlainBytes) {
  StateStore store(words, kind, word_bits, plain_bytes);
  Oracle oracle;
  std::vector<int> per_shard(StateStore::kShards, 0);
  for (const auto& s : states) {
    const std::uint64_t h = store.key_hash(s.data());
    const int shard = StateStore::shard_of(h);
    ++per_shard[static_cast<std::size_t>(shard)];
    store.prefetch(shard, h, s.data());
    const std::size_t growth = store.growth_bytes(shard);
    const std::size_t before = store.shard_bytes(shard);
    const bool fresh = store.insert(shard, h, s.data());
    EXPECT_EQ(fresh, oracle.insert(s).second);
    if (store.size() != oracle.size()) return -1;  // (reported above)
    if (growth != 0) {
      EXPECT_LE(store.shard_bytes(shard), growth + stash_slack) << "growth_bytes mispredicted the grown shard";
      EXPECT_GE(store.shard_bytes(shard) + stash_slack, growth) << "growth_bytes mispredicted the grown shard";
    } else {
      // (only the compact stash of values that collide past the reach of
      // the displacement grows unannounced, by one small entry)
      EXPECT_LE(store.shard_bytes(shard), before + (stash_slack ? 32 : 0)) << "a shard grew unannounced";
    }
  }
  EXPECT_EQ(store.size(), oracle.size());
  std::set<std::int64_t> indices;
  for (const auto& s : oracle) {
    const std::int64_t i = store.find(s.data());
    EXPECT_GE(i, 0);
    EXPECT_LT(i, static_cast<std::int64_t>(store.total_slots()));
    indices.insert(i);
  }
  EXPECT_EQ(indices.size(), oracle.size()) << "two states share an index";
  if (states.size() > 10000) {
    for (int n : per_shard) EXPECT_GT(n, 0) << "a shard received nothing";
  }
  // States never inserted are not found.
  std::mt19937_64 rng(99);
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::uint64_t> s(static_cast<std::size_t>(words));
    for (std::size_t k = 0; k < s.size(); ++k) s[k] = rng() & (k < word_bits.size() ? low_bits(word_bits[k]) : low_bits(63));
    if (!oracle.count(s)) {
      EXPECT_EQ(store.find(s.data()), -1);
    }
  }
  return store.compact_shards();
}

std::vector<std::vector<std::uint64_t>> random_states(int words, std::uint64_t mask, int n, int distinct_halves,
                                                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> pool;  // a small pool makes halves repeat, as in a real model
  for (int i = 0; i < distinct_halves; ++i) pool.push_back(rng() & mask);
  std::vector<std::vector<std::uint64_t>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint64_t> s(static_cast<std::size_t>(words));
    for (auto& w : s) w = distinct_halves > 0 ? pool[rng() % pool.size()] : rng() & mask;
    out.push_back(std::move(s));
  }
  for (int i = 0; i < n / 4; ++i) out.push_back(out[rng() % out.size()]);
  return out;
}

TEST(StateStore, CompactOneWordMatchesTheOracle) {
  for (int bits : {8, 20, 40, 63}) {
    SCOPED_TRACE(bits);
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
    check_store(StoreKind::compact, 1, {bits}, random_states(1, mask, 60000, 0, static_cast<std::uint64_t>(bits)));
  }
}

// States chosen, through the inverse of the store's mix (StateKey), to
// collide: for each shard, runs of states whose mixed rest is consecutive
// (one home, different remainders), and states whose rests differ only in
// their home bits, 7 below the top (equal remainders); each twice.
std::vector<std::vector<std::uint64_t>> colliding_states(const std::vector<int>& word_bits) {
  const StateKey key(word_bits);
  const int rest = key.rest_bits();
  std::vector<std::vector<std::uint64_t>> states;
  auto add = [&](U128 mixed) {
    std::vector<std::uint64_t> state(word_bits.size());
    key.unpack(key.unmix(mixed), state.data());
    states.push_back(std::move(state));
  };
  for (std::uint64_t shard = 0; shard < 64; ++shard) {
    const U128 top = static_cast<U128>(shard) << rest;
    for (std::uint64_t i = 0; i < 100; ++i) add(top | ((static_cast<U128>(7) << (rest - 14)) + i));
    for (std::uint64_t home = 0; home < 100; ++home) add(top | (static_cast<U128>(home) << (rest - 7)) | 11);
  }
  const auto first = states;
  states.insert(states.end(), first.begin(), first.end());
  return states;
}
constexpr int kCollidingBits = 50;

TEST(StateStore, CompactOneWordStatesChosenToCollideInEveryShard) {
  check_store(StoreKind::compact, 1, {kCollidingBits}, colliding_states({kCollidingBits}), 200 * 32);
}

TEST(StateStore, CompactOneWordRefusesBitsBeyondTheDeclaredWidth) {
  StateStore store(1, StoreKind::compact, {10});
  const std::uint64_t s = std::uint64_t{1} << 12;
  EXPECT_THROW(store.key_hash(&s), std::logic_error);
}

TEST(StateStore, CompactMultiWordMatchesTheOracle) {
  const std::uint64_t mask = ~std::uint64_t{0} >> 1;
  for (int words : {2, 3, 4}) {
    SCOPED_TRACE(words);
    // halves drawn from a small pool (ids widen a few times) and all distinct (ids widen to 16 bits and more)
    check_store(StoreKind::compact, words, {}, random_states(words, mask, 11000, 300, 5 + static_cast<std::uint64_t>(words)));
    check_store(StoreKind::compact, words, {}, random_states(words, mask, 11000, 0, 50 + static_cast<std::uint64_t>(words)));
  }
}

// Two-word states with at most 70 usable bits are short: keyed and stored
// in one compact table, no tree. Widths: the wide mix (70 = 63 + 7, 67),
// and two words that pack into one 64-bit key (60 = 40 + 20).
const std::vector<std::vector<int>> kShortTwoWordWidths = {{63, 7}, {60, 7}, {40, 20}};

std::vector<std::vector<std::uint64_t>> random_short_states(const std::vector<int>& word_bits, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::uint64_t>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint64_t> s;
    for (int b : word_bits) s.push_back(rng() & low_bits(b));
    out.push_back(std::move(s));
  }
  for (int i = 0; i < n / 4; ++i) out.push_back(out[rng() % out.size()]);
  return out;
}

TEST(StateKey, WidthsThatHaveAKey) {
  EXPECT_EQ(StateKey::bits_for({5}), 8);  // BitMixer's least width
  EXPECT_EQ(StateKey::bits_for({63}), 63);
  EXPECT_EQ(StateKey::bits_for({40, 20}), 60);
  EXPECT_EQ(StateKey::bits_for({63, 7}), 70);
  EXPECT_EQ(StateKey::bits_for({63, 8}), 0);       // 71 bits: tree compression
  EXPECT_EQ(StateKey::bits_for({10, 10, 10}), 0);  // three words: hashed
  EXPECT_THROW(StateKey({63, 8}), std::logic_error);
}

TEST(StateKey, MixIsABijectionThatSpreadsEveryInputBitIntoTheShard) {
  for (const std::vector<int>& wb : std::vector<std::vector<int>>{{20}, {63}, {40, 20}, {60, 4}, {63, 1}, {60, 7}, {63, 7}}) {
    const StateKey key(wb);
    SCOPED_TRACE(key.bits());
    std::mt19937_64 rng(static_cast<std::uint64_t>(key.bits()));
    const U128 top = static_cast<U128>(1) << key.bits();
    std::set<std::pair<std::uint64_t, std::uint64_t>> mixed;
    std::vector<U128> values;
    for (int i = 0; i < 5000; ++i) {
      const U128 v = ((static_cast<U128>(rng()) << 64) | rng()) & (top - 1);
      values.push_back(v);
      const U128 m = key.mix(v);
      ASSERT_LT(m, top);
      ASSERT_TRUE(key.unmix(m) == v);
      mixed.emplace(static_cast<std::uint64_t>(m >> 64), static_cast<std::uint64_t>(m));
      std::uint64_t state[2] = {0, 0};
      key.unpack(v, state);
      ASSERT_TRUE(key.pack(state) == v);
    }
    std::set<std::pair<std::uint64_t, std::uint64_t>> distinct;
    for (U128 v : values) distinct.emplace(static_cast<std::uint64_t>(v >> 64), static_cast<std::uint64_t>(v));
    EXPECT_EQ(mixed.size(), distinct.size());
    // Flipping any one input bit moves the shard (the hash's top 6 bits) of
    // nearly every value: 63 in 64 for an ideal mix.
    for (int bit = 0; bit < key.bits(); ++bit) {
      int moved = 0;
      for (int i = 0; i < 400; ++i) {
        const U128 v = values[static_cast<std::size_t>(i)];
        const std::uint64_t a = key.hash(key.mix(v));
        const std::uint64_t b = key.hash(key.mix(v ^ (static_cast<U128>(1) << bit)));
        moved += StateStore::shard_of(a) != StateStore::shard_of(b) ? 1 : 0;
      }
      EXPECT_GT(moved, 340) << "input bit " << bit << " hardly reaches the shard";
    }
  }
}

TEST(StateKey, RefusesBitsBeyondEachWordsWidth) {
  const StateKey key({63, 7});
  const std::uint64_t in_range[2] = {low_bits(63), low_bits(7)};
  EXPECT_NO_THROW(key.pack(in_range));
  const std::uint64_t second_too_wide[2] = {0, std::uint64_t{1} << 7};
  EXPECT_THROW(key.pack(second_too_wide), std::logic_error);
  const StateKey narrow({40, 20});
  const std::uint64_t first_too_wide[2] = {std::uint64_t{1} << 40, 0};
  EXPECT_THROW(narrow.pack(first_too_wide), std::logic_error);
}

TEST(StateKey, OneWordHashIsTheGeneralPathsHash) {
  // The search's shortcut for one-word keys (hash_of_word) must file every
  // state where the general path (hash(of(state))) does, including the
  // narrow widths BitMixer widens to 8 bits, and refuse the same stray bits.
  for (int width : {3, 8, 20, 56, 61, 63}) {
    const StateKey key({width});
    SCOPED_TRACE(width);
    std::mt19937_64 rng(static_cast<std::uint64_t>(width));
    for (int i = 0; i < 2000; ++i) {
      const std::uint64_t word = rng() & low_bits(width);
      ASSERT_EQ(key.hash_of_word(word), key.hash(key.of(&word)));
    }
    const std::uint64_t stray = std::uint64_t{1} << width;
    EXPECT_THROW(key.hash_of_word(stray), std::logic_error);
    EXPECT_THROW(key.of(&stray), std::logic_error);
  }
}

TEST(StateStore, CompactShortTwoWordMatchesTheOracle) {
  for (const auto& wb : kShortTwoWordWidths) {
    SCOPED_TRACE(StateKey::bits_for(wb));
    EXPECT_EQ(StateStore(2, StoreKind::compact, wb).kind(), StoreKind::compact);
    check_store(StoreKind::compact, 2, wb, random_short_states(wb, 60000, static_cast<std::uint64_t>(wb[1])));
  }
}

TEST(StateStore, CompactShortTwoWordStatesChosenToCollideInEveryShard) {
  check_store(StoreKind::compact, 2, {63, 7}, colliding_states({63, 7}), 200 * 32);
  EXPECT_EQ(check_store(StoreKind::automatic, 2, {63, 7}, colliding_states({63, 7}), 200 * 32, StateStore::kShards * 1024),
            StateStore::kShards);
}

TEST(StateStore, AutomaticShortTwoWordChangesEachShardToCompactAtItsShare) {
  // 16 KiB a shard: a plain shard of two-word states doubles up to 1024
  // slots and changes at its 769th state.
  const auto states = random_short_states({63, 7}, 60000, 70);
  EXPECT_EQ(check_store(StoreKind::automatic, 2, {63, 7}, states, 0, StateStore::kShards * 16384), StateStore::kShards);
  EXPECT_EQ(check_store(StoreKind::automatic, 2, {63, 7}, states), 0);
}

TEST(StateStore, PlainMatchesTheOracle) {
  const std::uint64_t mask = ~std::uint64_t{0} >> 1;
  check_store(StoreKind::plain, 1, {}, random_states(1, mask, 30000, 0, 1));
  check_store(StoreKind::plain, 2, {}, random_states(2, mask, 30000, 200, 2));
}

// A two-word system: a walk over a grid of (x, y) with x in word 0 and y in
// word 1, where x steps by 1 or 7 mod 1000 and y by 1 mod 200; the property
// "x + y != 1100" is violated, so a counterexample is rebuilt through find.
class GridSystem final : public checker::TransitionSystem {
 public:
  int words() const override { return 2; }
  void initial_state(std::uint64_t* out) const override { out[0] = 0; out[1] = 0; }
  checker::PropertyMask properties() const override { return 1; }
  checker::PropertyMask deadlock_property() const override { return 0; }
  std::unique_ptr<checker::Expander> make_expander() const override { return std::make_unique<Ex>(); }

 private:
  class Ex final : public checker::Expander {
   public:
    checker::Expansion expand(const std::uint64_t* s, checker::SuccessorVisitor& visit, checker::PropertyMask) override {
      const std::uint64_t a[2] = {(s[0] + 1) % 1000, s[1]};
      const std::uint64_t b[2] = {(s[0] + 7) % 1000, s[1]};
      const std::uint64_t c[2] = {s[0], (s[1] + 1) % 200};
      visit(a, 0, 0);
      visit(b, 1, 0);
      visit(c, 2, 0);
      checker::Expansion e;
      e.state_violations = s[0] + s[1] == 1100 ? 1 : 0;
      return e;
    }
  };
};

TEST(StateStore, SearchGivesTheSameCountsWithEitherLayoutAndAnyThreads) {
  const GridSystem sys;
  std::vector<checker::CheckResult> results;
  for (StoreKind kind : {StoreKind::compact, StoreKind::plain}) {
    for (int threads : {1, 2}) {
      checker::CheckDef def;
      def.store = kind;
      def.threads = threads;
      def.properties = 0;  // explore everything
      results.push_back(checker::breadth_first_search(sys, def));
    }
  }
  for (const auto& r : results) {
    EXPECT_TRUE(r.exhausted);
    EXPECT_EQ(r.stats.states, 1000u * 200u);
    EXPECT_EQ(r.stats.transitions, 3u * 1000u * 200u);
    EXPECT_EQ(r.stats.depth, results[0].stats.depth);
  }
  // the compact layout keeps a state in less than the plain one's 2 words
  EXPECT_LT(results[0].stats.bytes_per_state, results[2].stats.bytes_per_state / 2);
}

TEST(StateStore, CounterexampleRebuiltThroughTheCompactStore) {
  const GridSystem sys;
  checker::CheckDef def;
  def.properties = 1;
  def.store = StoreKind::compact;
  const checker::CheckResult r = checker::breadth_first_search(sys, def);
  ASSERT_EQ(r.outcomes.size(), 1u);
  ASSERT_EQ(r.outcomes[0].verdict, checker::Verdict::Violated);
  ASSERT_TRUE(r.outcomes[0].trace.has_value());
  const auto& states = r.outcomes[0].trace->states;
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back()[0] + states.back()[1], 1100u);
  EXPECT_EQ(states.size() - 1, r.outcomes[0].depth);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const auto& s = states[i];
    const auto& t = states[i + 1];
    const bool step = (t[1] == s[1] && (t[0] == (s[0] + 1) % 1000 || t[0] == (s[0] + 7) % 1000)) ||
                      (t[0] == s[0] && t[1] == (s[1] + 1) % 200);
    EXPECT_TRUE(step) << "step " << i << " is not a transition";
  }
  def.store = StoreKind::plain;
  const checker::CheckResult p = checker::breadth_first_search(sys, def);
  EXPECT_EQ(p.outcomes[0].depth, r.outcomes[0].depth);
}

TEST(StateStore, ProtocolInstanceSameWithEitherLayout) {
  RunSpec spec{.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "ir-loss"};
  spec.store = StoreKind::compact;
  const CheckRun compact = run_check(spec);
  spec.store = StoreKind::plain;
  const CheckRun plain = run_check(spec);
  EXPECT_EQ(compact.result.stats.states, plain.result.stats.states);
  EXPECT_EQ(compact.result.stats.transitions, plain.result.stats.transitions);
  ASSERT_EQ(compact.result.outcomes.size(), plain.result.outcomes.size());
  for (std::size_t i = 0; i < compact.result.outcomes.size(); ++i) {
    EXPECT_EQ(compact.result.outcomes[i].verdict, plain.result.outcomes[i].verdict);
    EXPECT_EQ(compact.result.outcomes[i].depth, plain.result.outcomes[i].depth);
  }
  EXPECT_LT(compact.result.stats.bytes_per_state, plain.result.stats.bytes_per_state);
}

// Organism 2 with four free robots: 70 bits in two words, the widest short
// state (the wide mix). The first levels, cut at a level's end, give the
// same counts in every layout, compact in less than half the plain bytes.
TEST(StateStore, ProtocolInstanceOfSeventyBitsSameInEveryLayout) {
  RunSpec spec{.shape = "organism2", .free_robots = 4, .faults = "ir-loss", .max_states = 100000};
  const model::AbstractModel m(instance_for(spec));
  ASSERT_EQ(m.words(), 2);
  ASSERT_EQ(m.word_bits(0) + m.word_bits(1), 70);
  std::vector<CheckRun> runs;
  for (StoreKind kind : {StoreKind::plain, StoreKind::compact, StoreKind::automatic}) {
    spec.store = kind;
    spec.plain_store_bytes = StateStore::kShards * 32768;  // automatic: changes at about 1,540 states a shard
    runs.push_back(run_check(spec));
  }
  for (const CheckRun& r : runs) {
    EXPECT_EQ(r.result.stats.states, runs[0].result.stats.states);
    EXPECT_EQ(r.result.stats.transitions, runs[0].result.stats.transitions);
    EXPECT_EQ(r.result.stats.depth, runs[0].result.stats.depth);
    ASSERT_EQ(r.result.outcomes.size(), runs[0].result.outcomes.size());
    for (std::size_t i = 0; i < r.result.outcomes.size(); ++i) {
      EXPECT_EQ(r.result.outcomes[i].verdict, runs[0].result.outcomes[i].verdict);
    }
  }
  EXPECT_GT(runs[0].result.stats.bytes_per_state, 16.0);
  EXPECT_LT(runs[1].result.stats.bytes_per_state, runs[0].result.stats.bytes_per_state / 2);
  EXPECT_LT(runs[2].result.stats.bytes_per_state, runs[0].result.stats.bytes_per_state);
}

}  // namespace
}  // namespace morphcheck::testing

namespace morphcheck::testing {
namespace {
TEST(StateStore, AutomaticIsPlainThenCompactForShortStatesAndPlainForLonger) {
  EXPECT_EQ(StateStore(1).kind(), StoreKind::automatic);
  EXPECT_EQ(StateStore(2).kind(), StoreKind::plain);
  EXPECT_EQ(StateStore(2, StoreKind::automatic, {63, 7}).kind(), StoreKind::automatic);
  EXPECT_EQ(StateStore(2, StoreKind::automatic, {63, 8}).kind(), StoreKind::plain);
  EXPECT_EQ(StateStore(2, StoreKind::compact).kind(), StoreKind::compact);
  EXPECT_EQ(StateStore(1, StoreKind::plain).kind(), StoreKind::plain);
  EXPECT_EQ(StateStore(1).compact_shards(), 0);
  EXPECT_EQ(StateStore(1, StoreKind::compact).compact_shards(), StateStore::kShards);
}

TEST(StateStore, AutomaticOneWordChangesEachShardToCompactAtItsShareAndMatchesTheOracle) {
  // 8 KiB a shard: a plain shard of one-word states doubles up to 1024
  // slots and changes at its 769th state, so 60,000 states change every shard, each with its states
  // still found, new ones still new, and the change announced by
  // growth_bytes like any growth.
  const std::uint64_t mask = (std::uint64_t{1} << 40) - 1;
  const auto states = random_states(1, mask, 60000, 0, 77);
  EXPECT_EQ(check_store(StoreKind::automatic, 1, {40}, states, 0, StateStore::kShards * 8192), StateStore::kShards);
  // Under the default share the same states stay plain.
  EXPECT_EQ(check_store(StoreKind::automatic, 1, {40}, states), 0);
  // At about 766 states a shard, some shards have changed and others not yet.
  const std::vector<std::vector<std::uint64_t>> first(states.begin(), states.begin() + 49000);
  const int changed = check_store(StoreKind::automatic, 1, {40}, first, 0, StateStore::kShards * 8192);
  EXPECT_GT(changed, 0);
  EXPECT_LT(changed, StateStore::kShards);
}

TEST(StateStore, AutomaticOneWordStatesChosenToCollideAcrossTheChange) {
  EXPECT_EQ(check_store(StoreKind::automatic, 1, {kCollidingBits}, colliding_states({kCollidingBits}), 200 * 32, StateStore::kShards * 1024),
            StateStore::kShards);
}

TEST(StateStore, SearchWhoseStoreChangesLayoutMidwayCountsAsEitherLayout) {
  RunSpec spec{.shape = "organism2", .strategy = kSingle, .free_robots = 2, .faults = "ir-loss,jostle"};
  spec.store = StoreKind::plain;
  const CheckRun plain = run_check(spec);
  for (int threads : {1, 2}) {
    spec.threads = threads;
    spec.store = StoreKind::automatic;
    // a share that the organism's tens of thousands of states pass
    spec.plain_store_bytes = StateStore::kShards * 4096;
    const CheckRun mixed = run_check(spec);
    EXPECT_EQ(mixed.result.stats.states, plain.result.stats.states);
    EXPECT_EQ(mixed.result.stats.transitions, plain.result.stats.transitions);
    ASSERT_EQ(mixed.result.outcomes.size(), plain.result.outcomes.size());
    for (std::size_t i = 0; i < mixed.result.outcomes.size(); ++i) {
      EXPECT_EQ(mixed.result.outcomes[i].verdict, plain.result.outcomes[i].verdict);
      EXPECT_EQ(mixed.result.outcomes[i].depth, plain.result.outcomes[i].depth);
    }
    EXPECT_LT(mixed.result.stats.bytes_per_state, plain.result.stats.bytes_per_state);
  }
}
}  // namespace
}  // namespace morphcheck::testing
