#pragma once
// The key the visited set files a short state under (state_store.cpp): the
// state's usable bits packed into one number and mixed by a bijection, so
// that its top bits choose the shard and the home slot evenly and what
// remains can be stored in place of the state (quotienting).
//
// "Short" is at most kMaxBits bits: one word, or two whose usable bits add
// up to at most 70 (organism 2 with K = 4 free robots needs 70). Below the
// shard's bits such a key keeps at most 64, one compact-table value. A
// longer state has no key; the store hashes it and, compact, splits it in
// halves (tree compression).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "compact_table.hpp"

namespace morphcheck::checker::detail {

__extension__ using U128 = unsigned __int128;

class StateKey {
 public:
  static constexpr int kShardBits = 6;
  static constexpr int kMaxBits = 64 + kShardBits;
  static constexpr int kMinBits = 8;  // BitMixer's least width

  /// The bits a key of these words needs (their usable bits, added), or 0
  /// if they have no key: more than two words, or more than kMaxBits.
  static int bits_for(const std::vector<int>& word_bits) {
    if (word_bits.empty() || word_bits.size() > 2) return 0;
    int n = 0;
    for (int b : word_bits) n += b;
    return n > kMaxBits ? 0 : std::max(n, kMinBits);
  }

  /// `word_bits`: the low bits each word may have set (bits_for must be > 0).
  explicit StateKey(const std::vector<int>& word_bits)
      : bits_(bits_for(word_bits)),
        first_(word_bits.empty() ? 0 : word_bits[0]),
        second_(word_bits.size() < 2 ? 0 : word_bits[1]),
        words_(static_cast<int>(word_bits.size())),
        mixer_(std::min(bits_, 64)) {
    if (bits_ == 0) throw std::logic_error("StateKey: the state has no key (too wide)");
    for (int b : word_bits) {
      if (b < 1 || b > 63) throw std::logic_error("StateKey: a word's usable bits out of range");
    }
  }

  int bits() const { return bits_; }

  /// The state's bits as one number below 2^bits (word 1's above word 0's).
  U128 pack(const std::uint64_t* state) const {
    U128 v = within(state[0], first_);
    if (words_ == 2) v |= static_cast<U128>(within(state[1], second_)) << first_;
    return v;
  }
  /// pack's inverse.
  void unpack(U128 v, std::uint64_t* state) const {
    state[0] = static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << first_) - 1);
    if (words_ == 2) state[1] = static_cast<std::uint64_t>(v >> first_);
  }

  /// A bijection on the numbers below 2^bits. Up to 64 bits, BitMixer. Up
  /// to 70, three bijective steps: mix the low 64 bits; xor the top bits
  /// (above 64) with the top of that mix; mix the top 64 bits. Every input
  /// bit then reaches the top 64, which choose shard and home.
  U128 mix(U128 v) const {
    if (bits_ <= 64) return mixer_.mix(static_cast<std::uint64_t>(v));
    const int h = bits_ - 64;
    std::uint64_t lo = mixer_.mix(static_cast<std::uint64_t>(v));
    std::uint64_t hi = static_cast<std::uint64_t>(v >> 64) ^ (lo >> (64 - h));
    const std::uint64_t low_keep = lo & ((std::uint64_t{1} << h) - 1);
    const std::uint64_t top = mixer_.mix((hi << (64 - h)) | (lo >> h));
    lo = (top << h) | low_keep;
    hi = top >> (64 - h);
    return (static_cast<U128>(hi) << 64) | lo;
  }
  U128 unmix(U128 v) const {
    if (bits_ <= 64) return mixer_.unmix(static_cast<std::uint64_t>(v));
    const int h = bits_ - 64;
    std::uint64_t lo = static_cast<std::uint64_t>(v);
    std::uint64_t hi = static_cast<std::uint64_t>(v >> 64);
    const std::uint64_t low_keep = lo & ((std::uint64_t{1} << h) - 1);
    const std::uint64_t top = mixer_.unmix((hi << (64 - h)) | (lo >> h));
    lo = (top << h) | low_keep;
    hi = (top >> (64 - h)) ^ (lo >> (64 - h));
    lo = mixer_.unmix(lo);
    return (static_cast<U128>(hi) << 64) | lo;
  }

  /// The mixed key of a state.
  U128 of(const std::uint64_t* state) const { return mix(pack(state)); }
  /// hash(of(state)) for a one-word key, without the 128-bit detour: the
  /// search computes it for every successor.
  std::uint64_t hash_of_word(std::uint64_t word) const { return mixer_.mix(within(word, first_)) << (64 - bits_); }
  /// Its top 64 bits, left-aligned (a shorter key is shifted up): the top
  /// kShardBits choose the shard, the next ones the plain slot.
  std::uint64_t hash(U128 key) const {
    return bits_ <= 64 ? static_cast<std::uint64_t>(key) << (64 - bits_) : static_cast<std::uint64_t>(key >> (bits_ - 64));
  }
  /// The bits below the shard's: the value a compact table keeps.
  int rest_bits() const { return bits_ - kShardBits; }
  std::uint64_t rest(U128 key) const {
    return static_cast<std::uint64_t>(key & ((static_cast<U128>(1) << rest_bits()) - 1));
  }
  /// The same from hash(key) alone, when the key has no more bits than the hash.
  bool rest_in_hash() const { return bits_ <= 64; }
  std::uint64_t rest_from_hash(std::uint64_t hash) const {
    return (hash << kShardBits) >> (64 - rest_bits());
  }

 private:
  // The word, refused if it has bits set at or above `width`.
  static std::uint64_t within(std::uint64_t word, int width) {
    if ((word >> width) != 0) throw std::logic_error("a state has bits set beyond the width its system declared");
    return word;
  }

  int bits_;
  int first_;   // word 0's usable bits (1..63)
  int second_;  // word 1's, or 0
  int words_;
  BitMixer mixer_;  // on min(bits, 64): the whole key, or a wide key's low and top 64 bits
};

}  // namespace morphcheck::checker::detail
