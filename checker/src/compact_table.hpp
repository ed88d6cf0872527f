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
/// Linear probing, kept in Robin Hood order and, within a home, in order of
/// remainder: the slots are sorted by value. So the displacement stays
/// small (at most kMaxDisplacement; a slot stores displacement + 1, and 0 is
/// an empty slot), a probe stops as soon as it passes where the value would
/// be, and a growth is one sequential merge (each value, in order, goes to
/// its new home or just after the value before it: no probing, no shifting).
/// A value that cannot be placed within that displacement (values chosen to
/// collide; at a load of at most 0.85 with mixed values, practically never)
/// goes to a side stash, so no input makes the table grow without bound,
/// and the table grows only when full() said it would.
///
/// The table grows when 85% full, to the largest capacity that keeps it
/// within 7.5 bytes a value (next_capacity), and at least by 1/8: a slot of
/// 43 bits (a table of half a million homes of a 61-bit state) grows by
/// about 1/5 (load 0.72-0.85, each value moved about 6 times in all), one
/// of 48 bits by 1/8 (load 0.75-0.85, moved about 9 times), so the 8 bytes
/// a state hold either way; the merge makes a move cheap (sequential, a
/// few ns).
class CompactTable {
 public:
  static constexpr int kDisplacementBits = 6;
  static constexpr std::size_t kMaxDisplacement = (std::size_t{1} << kDisplacementBits) - 2;
  static constexpr std::size_t kInitialCapacity = 64;
  /// Bytes a value a growth may leave the table at (issue 12 asks at most 8
  /// a state; the rest is room for the spare slots and rounding).
  static constexpr double kTargetBytes = 7.5;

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
  std::size_t stashed() const { return stash_.size(); }
  /// Positions find's answers range over (slots, then the stash).
  std::size_t positions() const { return slots_ + stash_.size(); }
  std::size_t bytes() const {
    return data_.capacity() * sizeof(std::uint64_t) + stash_.size() * kStashEntryBytes;
  }
  /// The next insert grows the table first (to grown_bytes()).
  bool full() const { return (count_ + 1) * 20 > capacity_ * 17; }
  std::size_t grown_bytes() const { return bytes_for(rest_bits_, next_capacity()); }
  /// What the next growth makes of the capacity: as large as keeps the
  /// table within kTargetBytes a value (so it is moved fewer times), with
  /// the current slot width (a larger table's is the same or a bit less),
  /// and never less than grown(capacity), at most twice the capacity.
  std::size_t next_capacity() const {
    const std::size_t at_least = grown(capacity_);
    const double values = static_cast<double>(size() + 1);
    const double bits = (kTargetBytes * values - 3 * sizeof(std::uint64_t)) * 8.0;
    const double slots = bits / static_cast<double>(width_) - static_cast<double>(kMaxDisplacement + 2);
    if (!(slots > static_cast<double>(at_least))) return at_least;
    return std::min(static_cast<std::size_t>(slots), 2 * capacity_);
  }
  int slot_bits() const { return width_; }

  void prefetch(std::uint64_t value) const {
    const std::size_t bit = split(value).home * static_cast<std::size_t>(width_);
    __builtin_prefetch(reinterpret_cast<const unsigned char*>(data_.data()) + (bit >> 3));
  }

  /// True if the value was new.
  bool insert(std::uint64_t value) {
    if (full()) grow();
    return add(value);
  }

  /// Position of the value in [0, positions()), or -1.
  std::int64_t find(std::uint64_t value) const {
    const auto [home, rem] = split(value);
    std::size_t pos = home;
    for (std::size_t d = 0; d <= kMaxDisplacement; ++d, ++pos) {
      const std::uint64_t s = get(pos);
      if (s == 0) break;
      const std::uint64_t sd = (s & kDispMask) - 1;
      if (sd < d) break;  // past this home's values
      if (sd == d) {
        const std::uint64_t sr = s >> kDisplacementBits;
        if (sr == rem) return static_cast<std::int64_t>(pos);
        if (sr > rem) break;  // past where it would be
      }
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
  std::uint64_t get(std::size_t pos) const { return get_bit(pos * static_cast<std::size_t>(width_)); }
  std::uint64_t get_bit(std::size_t bit) const {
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
      if (sd == d) {
        const std::uint64_t sr = s >> kDisplacementBits;
        if (sr == rem) return Placed::present;
        if (sr > rem) break;  // its place in the home's sorted run
      }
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

  bool add(std::uint64_t value) {
    switch (place(value)) {
      case Placed::added: return true;
      case Placed::present: return false;
      case Placed::overflow: break;
    }
    if (find_in_stash(value) >= 0) return false;
    stash_.emplace(value, stash_.size());
    return true;
  }

  /// Sets an empty slot of a fresh table (its bits are zero): an or into
  /// aligned words, so consecutive slots do not stall on store forwarding.
  void put_fresh(std::size_t pos, std::uint64_t s) {
    const std::size_t bit = pos * static_cast<std::size_t>(width_);
    const unsigned o = bit % 64;
    std::uint64_t* d = data_.data() + bit / 64;
    d[0] |= s << o;
    if (o + static_cast<unsigned>(width_) > 64) d[1] |= s >> (64 - o);
  }

  /// The merge: the slots hold the values in increasing order, and so do
  /// the new homes (v / R' with R' < R), so each value goes to its new home
  /// or, if that is taken, to the slot after the previous value's. What
  /// would land beyond the displacement's reach, and the stash, are added
  /// afterwards the ordinary way (in their order, so the result is
  /// deterministic).
  void grow() {
    CompactTable bigger(rest_bits_, next_capacity());
    std::vector<std::uint64_t> later;
    std::size_t next = 0;
    const auto w = static_cast<std::size_t>(width_);
    for (std::size_t pos = 0, bit = 0; pos < slots_; ++pos, bit += w) {
      const std::uint64_t s = get_bit(bit);
      if (s == 0) continue;
      const std::uint64_t value = (pos - ((s & kDispMask) - 1)) * divisor_ + (s >> kDisplacementBits);
      const auto [home, rem] = bigger.split(value);
      const std::size_t at = std::max<std::size_t>(next, home);
      if (at - home > kMaxDisplacement) {
        later.push_back(value);
        continue;
      }
      bigger.put_fresh(at, (rem << kDisplacementBits) | (at - home + 1));
      next = at + 1;
    }
    bigger.count_ = count_ - later.size();
    if (!stash_.empty()) {
      std::vector<std::pair<std::size_t, std::uint64_t>> by_order;
      for (const auto& [value, order] : stash_) by_order.emplace_back(order, value);
      std::sort(by_order.begin(), by_order.end());
      for (const auto& [order, value] : by_order) later.push_back(value);
    }
    for (std::uint64_t value : later) bigger.add(value);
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
