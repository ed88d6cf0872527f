#pragma once
// The pieces of the compact visited set (state_store.cpp): an invertible
// mix of a few bits, and a table of such mixed values that stores only what
// a slot's position does not already say (quotienting, as in Cleary's
// compact hashing). Lossless: every value can be rebuilt from its slot.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace morphcheck::checker::detail {

/// A bijection on the values of `bits` bits (8..64): murmur's finaliser
/// (xor-shift, multiply, xor-shift, multiply, xor-shift) taken mod 2^bits.
/// The shift is at least half the width, so each xor-shift is its own
/// inverse, and the multipliers are odd, so they have inverses mod 2^bits.
class BitMixer {
 public:
  explicit BitMixer(int bits)
      : bits_(bits), shift_((bits + 1) / 2), mask_(bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1) {
    if (bits < 8 || bits > 64) throw std::logic_error("BitMixer: width out of range");
    i1_ = inverse(m1_) & mask_;
    i2_ = inverse(m2_) & mask_;
  }
  int bits() const { return bits_; }
  std::uint64_t mask() const { return mask_; }
  std::uint64_t mix(std::uint64_t x) const {
    x ^= x >> shift_;
    x = (x * m1_) & mask_;
    x ^= x >> shift_;
    x = (x * m2_) & mask_;
    x ^= x >> shift_;
    return x;
  }
  std::uint64_t unmix(std::uint64_t y) const {
    y ^= y >> shift_;
    y = (y * i2_) & mask_;
    y ^= y >> shift_;
    y = (y * i1_) & mask_;
    y ^= y >> shift_;
    return y;
  }

 private:
  static std::uint64_t inverse(std::uint64_t odd) {
    std::uint64_t x = odd;  // Newton: each step doubles the correct low bits
    for (int i = 0; i < 6; ++i) x *= 2 - odd * x;
    return x;
  }
  static constexpr std::uint64_t m1_ = 0xff51afd7ed558ccdULL;
  static constexpr std::uint64_t m2_ = 0xc4ceb9fe1a85ec53ULL;
  int bits_;
  int shift_;
  std::uint64_t mask_;
  std::uint64_t i1_ = 0;
  std::uint64_t i2_ = 0;
};

/// A set of distinct values below 2^rest_bits (values the caller has mixed,
/// so they are spread evenly). With C home positions, value v belongs at
/// home v / R (R = ceil(2^rest_bits / C)), and its slot keeps only the
/// remainder v % R and its displacement from home: about
/// rest_bits - log2(C) + 6 bits, packed back to back.
///
/// Linear probing, kept in Robin Hood order (slots sorted by home), so that
/// the displacement stays small (at most kMaxDisplacement; a slot stores
/// displacement + 1, and 0 is an empty slot) and a probe for an absent value
/// stops as soon as it passes the values of its home. A value that cannot
/// be placed within that displacement (values chosen to collide; at a load
/// of at most 0.85 with mixed values, practically never) goes to a side
/// stash, so no input makes the table grow without bound, and the table
/// grows only when full() said it would.
///
/// The table grows by 1/8 when 85% full: the load stays between 0.75 and
/// 0.85 (growing rehashes everything, sequentially, and is cheap next to
/// the random probes).
class CompactTable {
 public:
  static constexpr int kDisplacementBits = 6;
  static constexpr std::size_t kMaxDisplacement = (std::size_t{1} << kDisplacementBits) - 2;
  static constexpr std::size_t kInitialCapacity = 64;

  explicit CompactTable(int rest_bits, std::size_t capacity = kInitialCapacity) : rest_bits_(rest_bits) {
    if (rest_bits < 1 || rest_bits > 64) throw std::logic_error("CompactTable: width out of range");
    layout(std::max(capacity, kInitialCapacity));  // from 64 homes on, a slot fits in 64 bits
  }

  int rest_bits() const { return rest_bits_; }
  std::size_t capacity() const { return capacity_; }
  static std::size_t grown(std::size_t capacity) { return capacity + std::max<std::size_t>(8, capacity / 8); }
  /// Bytes of a table of this width and capacity (its stash aside).
  static std::size_t bytes_for(int rest_bits, std::size_t capacity) {
    return words_for(capacity, width_for(rest_bits, capacity)) * sizeof(std::uint64_t);
  }
  std::size_t size() const { return count_ + stash_.size(); }
  /// Positions find's answers range over (slots, then the stash).
  std::size_t positions() const { return slots_ + stash_.size(); }
  std::size_t bytes() const {
    return data_.capacity() * sizeof(std::uint64_t) + stash_.size() * kStashEntryBytes;
  }
  /// The next insert grows the table first (to grown_bytes()).
  bool full() const { return (count_ + 1) * 20 > capacity_ * 17; }
  std::size_t grown_bytes() const { return bytes_for(rest_bits_, grown(capacity_)); }
  int slot_bits() const { return width_; }

  void prefetch(std::uint64_t value) const {
    const std::size_t bit = split(value).home * static_cast<std::size_t>(width_);
    __builtin_prefetch(reinterpret_cast<const unsigned char*>(data_.data()) + (bit >> 3));
  }

  /// True if the value was new.
  bool insert(std::uint64_t value) {
    if (full()) grow();
    switch (place(value)) {
      case Placed::added: return true;
      case Placed::present: return false;
      case Placed::overflow: break;
    }
    if (find_in_stash(value) >= 0) return false;
    stash_.emplace(value, stash_.size());
    return true;
  }

  /// Position of the value in [0, positions()), or -1.
  std::int64_t find(std::uint64_t value) const {
    const auto [home, rem] = split(value);
    std::size_t pos = home;
    for (std::size_t d = 0; d <= kMaxDisplacement; ++d, ++pos) {
      const std::uint64_t s = get(pos);
      if (s == 0) break;
      const std::uint64_t sd = (s & kDispMask) - 1;
      if (sd < d) break;
      if (sd == d && (s >> kDisplacementBits) == rem) return static_cast<std::int64_t>(pos);
    }
    const std::int64_t in_stash = find_in_stash(value);
    return in_stash < 0 ? -1 : static_cast<std::int64_t>(slots_) + in_stash;
  }

  /// Calls f(value) for every stored value.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t pos = 0; pos < slots_; ++pos) {
      const std::uint64_t s = get(pos);
      if (s == 0) continue;
      const std::uint64_t home = pos - ((s & kDispMask) - 1);
      f(home * divisor_ + (s >> kDisplacementBits));
    }
    for (const auto& [value, order] : stash_) f(value);
  }

 private:
  enum class Placed { added, present, overflow };
  static constexpr std::uint64_t kDispMask = (std::uint64_t{1} << kDisplacementBits) - 1;
  static constexpr std::size_t kStashEntryBytes = 32;  // an unordered_map node, roughly

  static std::uint64_t divisor_for(int rest_bits, std::size_t capacity) {
    const std::uint64_t top = rest_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << rest_bits) - 1;
    return top / capacity + 1;  // >= ceil(2^rest_bits / capacity): homes stay below capacity
  }
  static int width_for(int rest_bits, std::size_t capacity) {
    return static_cast<int>(std::bit_width(divisor_for(rest_bits, capacity) - 1)) + kDisplacementBits;
  }
  static std::size_t slots_for(std::size_t capacity) { return capacity + kMaxDisplacement + 2; }
  static std::size_t words_for(std::size_t capacity, int width) {
    // Two spare words: a slot is read as 16 bytes from its first byte.
    return (slots_for(capacity) * static_cast<std::size_t>(width) + 63) / 64 + 2;
  }

  void layout(std::size_t capacity) {
    capacity_ = capacity;
    slots_ = slots_for(capacity);
    divisor_ = divisor_for(rest_bits_, capacity);
    reciprocal_ = divisor_ == 1 ? 0 : ~std::uint64_t{0} / divisor_;
    width_ = width_for(rest_bits_, capacity);
    slot_mask_ = width_ >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width_) - 1;
    data_.assign(words_for(capacity, width_), 0);
    count_ = 0;
  }

  __extension__ using U128 = unsigned __int128;
  struct Split {
    std::uint64_t home;
    std::uint64_t rem;
  };
  /// value / divisor and value % divisor, by a multiply with the
  /// reciprocal (a division would cost more than the rest of a probe): the
  /// estimate is low by at most one.
  Split split(std::uint64_t value) const {
    if (divisor_ == 1) return {value, 0};
    std::uint64_t q = static_cast<std::uint64_t>((static_cast<U128>(value) * reciprocal_) >> 64);
    std::uint64_t r = value - q * divisor_;
    while (r >= divisor_) {
      ++q;
      r -= divisor_;
    }
    return {q, r};
  }
  std::uint64_t get(std::size_t pos) const {
    const std::size_t bit = pos * static_cast<std::size_t>(width_);
    if (width_ <= 57) {  // the slot lies within 8 bytes from its first byte
      std::uint64_t v;
      std::memcpy(&v, reinterpret_cast<const unsigned char*>(data_.data()) + (bit >> 3), sizeof v);
      return (v >> (bit & 7)) & slot_mask_;
    }
    U128 v;
    std::memcpy(&v, reinterpret_cast<const unsigned char*>(data_.data()) + (bit >> 3), sizeof v);
    return static_cast<std::uint64_t>(v >> (bit & 7)) & slot_mask_;
  }
  void set(std::size_t pos, std::uint64_t s) {
    const std::size_t bit = pos * static_cast<std::size_t>(width_);
    unsigned char* at = reinterpret_cast<unsigned char*>(data_.data()) + (bit >> 3);
    if (width_ <= 57) {
      std::uint64_t v;
      std::memcpy(&v, at, sizeof v);
      v &= ~(slot_mask_ << (bit & 7));
      v |= s << (bit & 7);
      std::memcpy(at, &v, sizeof v);
      return;
    }
    U128 v;
    std::memcpy(&v, at, sizeof v);
    v &= ~(static_cast<U128>(slot_mask_) << (bit & 7));
    v |= static_cast<U128>(s) << (bit & 7);
    std::memcpy(at, &v, sizeof v);
  }

  Placed place(std::uint64_t value) {
    const auto [home, rem] = split(value);
    std::size_t pos = home;
    std::size_t d = 0;
    for (;; ++pos, ++d) {
      if (d > kMaxDisplacement) return Placed::overflow;
      const std::uint64_t s = get(pos);
      if (s == 0) {
        set(pos, (rem << kDisplacementBits) | (d + 1));
        ++count_;
        return Placed::added;
      }
      const std::uint64_t sd = (s & kDispMask) - 1;
      if (sd < d) break;  // past the values of this home: absent
      if (sd == d && (s >> kDisplacementBits) == rem) return Placed::present;
    }
    // Make room at pos: shift the run up to the next empty slot by one,
    // each shifted value one further from its home.
    std::size_t end = pos;
    for (;; ++end) {
      if (end >= slots_) return Placed::overflow;
      const std::uint64_t s = get(end);
      if (s == 0) break;
      if ((s & kDispMask) - 1 >= kMaxDisplacement) return Placed::overflow;
    }
    shift_up(pos, end);
    set(pos, (rem << kDisplacementBits) | (d + 1));
    ++count_;
    return Placed::added;
  }

  /// Moves slots [pos, end) one up, each one further from home: the bits
  /// are shifted a word at a time, then each moved displacement gets +1 (it
  /// has room: place() checked), rather than slot by slot, whose
  /// overlapping unaligned reads and writes stall store forwarding.
  void shift_up(std::size_t pos, std::size_t end) {
    if (end == pos) return;
    const auto w = static_cast<unsigned>(width_);
    if (w >= 64) {
      for (std::size_t i = end; i > pos; --i) set(i, get(i - 1) + 1);
      return;
    }
    std::uint64_t* d = data_.data();
    const std::size_t lo = pos * w;
    const std::size_t hi = (end + 1) * w;  // bits [lo + w, hi) get the old [lo, hi - w)
    const std::size_t klo = lo / 64;
    const std::size_t khi = (hi - 1) / 64;
    const std::uint64_t old_lo = d[klo];
    const std::uint64_t old_hi = d[khi];
    for (std::size_t k = khi; k > klo; --k) d[k] = (d[k] << w) | (d[k - 1] >> (64 - w));
    const std::uint64_t low_keep = (std::uint64_t{1} << (lo % 64)) - 1;
    d[klo] = ((old_lo << w) & ~low_keep) | (old_lo & low_keep);
    if (hi % 64 != 0) {
      const std::uint64_t high_keep = ~std::uint64_t{0} << (hi % 64);
      d[khi] = (d[khi] & ~high_keep) | (old_hi & high_keep);
    }
    for (std::size_t i = pos + 1; i <= end; ++i) {
      const std::size_t bit = i * w;
      std::uint64_t& word = d[bit / 64];
      const std::uint64_t before = word;
      word += std::uint64_t{1} << (bit % 64);
      if (word < before) ++d[bit / 64 + 1];  // the field straddles two words
    }
  }

  std::int64_t find_in_stash(std::uint64_t value) const {
    if (stash_.empty()) return -1;
    const auto it = stash_.find(value);
    return it == stash_.end() ? -1 : static_cast<std::int64_t>(it->second);
  }

  void grow() {
    CompactTable bigger(rest_bits_, grown(capacity_));
    for_each([&](std::uint64_t v) { bigger.insert(v); });
    *this = std::move(bigger);
  }

  int rest_bits_;
  std::size_t capacity_ = 0;  // home positions
  std::size_t slots_ = 0;     // capacity + room for the last homes' displacement
  std::uint64_t divisor_ = 1;
  std::uint64_t reciprocal_ = 0;  // floor((2^64 - 1) / divisor)
  int width_ = 0;             // bits per slot
  std::uint64_t slot_mask_ = 0;
  std::size_t count_ = 0;     // values in slots
  std::vector<std::uint64_t> data_;
  std::unordered_map<std::uint64_t, std::size_t> stash_;  // value -> order of arrival
};

}  // namespace morphcheck::checker::detail
