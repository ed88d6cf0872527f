#pragma once
// The visited set: exact (lossless) states, split into shards by hash so
// that each shard can be filled by one thread with no locks.
//
// Two layouts (docs/checker.md, "Visited set"), and the default that uses
// both:
// - compact: a short state (one word, or two of at most 70 usable bits) is
//   mixed by a bijection; the top bits of the mix choose the shard and the
//   home slot, and only the rest is kept, bit-packed (quotienting). A longer
//   state is split in two halves, each interned per shard as a dense id,
//   and the pair of ids is stored the same way (tree compression).
// - plain: each slot holds the state's words, with the top bit of the last
//   word set as the "in use" marker.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace morphcheck::checker {

namespace detail {
class StateKey;
}

/// automatic: short states start plain (the faster layout) and a shard
/// changes to compact when its plain table would grow past its share of
/// `plain_bytes_limit` (memory matters only once the set is large); longer
/// states are plain (the compact layout's tree compression is 2.3 times
/// slower: docs/performance.md).
enum class StoreKind { automatic, compact, plain };

class TransitionSystem;

class StateStore {
 public:
  static constexpr int kShardBits = 6;
  static constexpr int kShards = 1 << kShardBits;

  /// What the automatic layout lets the plain tables take, all shards
  /// together, before their shards change to compact.
  static constexpr std::size_t kDefaultPlainBytes = std::size_t{1} << 30;

  /// `word_bits`: how many low bits of each word can be set (empty: 63
  /// each); the compact layout stores fewer bits when there are fewer, and
  /// a two-word state of at most 70 bits is short (one probe, no tree).
  /// `plain_bytes_limit`: see StoreKind::automatic.
  explicit StateStore(int words, StoreKind kind = StoreKind::automatic, std::vector<int> word_bits = {},
                      std::size_t plain_bytes_limit = kDefaultPlainBytes);
  ~StateStore();
  StateStore(const StateStore&) = delete;
  StateStore& operator=(const StateStore&) = delete;

  int words() const { return words_; }
  /// The layout asked for, resolved: automatic only for short states.
  StoreKind kind() const { return kind_; }
  /// How many shards are in the compact layout now.
  int compact_shards() const;
  /// The bits a short state's key has (0: the state is not short).
  int key_bits() const;
  /// A general-purpose hash of a state (XXH3).
  static std::uint64_t hash(const std::uint64_t* state, int words);
  /// The hash insert and prefetch take: its top bits are the shard.
  std::uint64_t key_hash(const std::uint64_t* state) const;
  static int shard_of(std::uint64_t hash) { return static_cast<int>(hash >> (64 - kShardBits)); }

  /// Inserts into its shard (`hash` is key_hash(state)); true if the state
  /// was new. Only one thread may insert into a given shard at a time.
  bool insert(int shard, std::uint64_t hash, const std::uint64_t* state);
  /// Hints the cache that this state will be inserted soon: the table is
  /// far larger than the caches and the search is bound by misses.
  void prefetch(int shard, std::uint64_t hash, const std::uint64_t* state) const;
  /// Index of a stored state in [0, total_slots()), distinct per state, or
  /// -1. Valid until the next insert.
  std::int64_t find(const std::uint64_t* state) const;
  /// What find's indices range over.
  std::size_t total_slots() const;

  std::size_t size() const;
  std::size_t bytes() const;
  /// Bytes of one shard's tables.
  std::size_t shard_bytes(int shard) const;
  /// Bytes the shard's tables will take after the next insert into it when
  /// that insert grows them (it always does then, first thing), or 0: the
  /// search asks before inserting, to stay within a memory limit.
  std::size_t growth_bytes(int shard) const;

 private:
  struct Shard;
  /// automatic: the shard's next plain growth would pass its share.
  bool switches_at_growth(const Shard& s) const;
  /// automatic: moves a plain shard's states into a compact table.
  void switch_to_compact(Shard& s) const;
  /// A short state's value in its shard's compact table.
  std::uint64_t compact_value(std::uint64_t key_hash, const std::uint64_t* state) const;

  int words_;
  StoreKind kind_;
  std::size_t plain_shard_limit_;  // automatic: bytes a plain shard may grow to
  std::unique_ptr<const detail::StateKey> key_;  // short states, compact or automatic
  std::vector<Shard> shards_;
};

/// What a system says of its states' usable bits, word by word (StateStore's `word_bits`).
std::vector<int> word_bits_of(const TransitionSystem& system);

}  // namespace morphcheck::checker
