#pragma once
// The visited set: exact (lossless) states in open-addressing tables split
// into shards by hash, so that each shard can be filled by one thread with
// no locks. A slot holds the state's words with the top bit of the last
// word set as the "in use" marker.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace morphcheck::checker {

class StateStore {
 public:
  static constexpr int kShardBits = 6;
  static constexpr int kShards = 1 << kShardBits;

  explicit StateStore(int words);

  int words() const { return words_; }
  static std::uint64_t hash(const std::uint64_t* state, int words);
  static int shard_of(std::uint64_t hash) { return static_cast<int>(hash >> (64 - kShardBits)); }

  /// Inserts into its shard; true if the state was new. Only one thread may
  /// insert into a given shard at a time.
  bool insert(int shard, std::uint64_t hash, const std::uint64_t* state);
  /// Hints the cache that a state with this hash will be inserted soon: the
  /// table is far larger than the caches and the search is bound by misses.
  void prefetch(int shard, std::uint64_t hash) const {
    const Shard& s = shards_[static_cast<std::size_t>(shard)];
    __builtin_prefetch(&s.slots[slot_of(s, hash) * static_cast<std::size_t>(words_)]);
  }
  /// Global slot index of a stored state, or -1.
  std::int64_t find(const std::uint64_t* state) const;
  /// Slots in all shards (what find's indices range over).
  std::size_t total_slots() const;

  std::size_t size() const;
  std::size_t bytes() const;
  /// Bytes of one shard's table.
  std::size_t shard_bytes(int shard) const {
    return shards_[static_cast<std::size_t>(shard)].slots.capacity() * sizeof(std::uint64_t);
  }
  /// Bytes of the table the next insert into this shard would allocate (it
  /// grows by half when three quarters full), or 0 when it fits: the search
  /// asks before inserting, to stay within a memory limit.
  std::size_t growth_bytes(int shard) const;

 private:
  struct Shard {
    std::vector<std::uint64_t> slots;  // capacity * words
    std::size_t capacity = 0;
    std::size_t count = 0;
  };
  std::size_t slot_of(const Shard& s, std::uint64_t hash) const;
  void grow(Shard& s);
  bool equal(const std::uint64_t* slot, const std::uint64_t* state) const;

  int words_;
  std::uint64_t marker_;
  std::vector<Shard> shards_;
};

}  // namespace morphcheck::checker
