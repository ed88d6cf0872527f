#pragma once
// Bit-packed fixed-size state vectors: fields of a few bits laid out in up
// to kMaxWords 64-bit words, never straddling a word. The top bit of the
// last word is kept free for the engine's "slot in use" marker.

#include <array>
#include <cstdint>
#include <vector>

namespace morphcheck::model {

inline constexpr int kMaxWords = 4;
using StateWords = std::array<std::uint64_t, kMaxWords>;

struct Field {
  std::uint8_t word = 0;
  std::uint8_t shift = 0;
  std::uint64_t mask = 0;  // unshifted
};

/// `count` values of 0..radix-1 packed as one mixed-radix number in one
/// field: the free robots' codes, which rarely fill a power of two.
struct FieldGroup {
  Field field;
  std::uint64_t radix = 1;
  int count = 0;
};

class StateCodec {
 public:
  /// Adds a field that can hold values 0..max_value; returns it.
  Field add(std::uint64_t max_value);
  /// Adds a group of `count` values below `radix`; throws std::length_error
  /// when their product does not fit in a word.
  FieldGroup add_group(std::uint64_t radix, int count);
  /// Words in use; throws std::length_error beyond kMaxWords.
  int words() const { return words_; }
  int bits_used() const { return bits_used_; }
  /// The low bits of word `word` that fields take.
  int word_bits(int word) const { return word + 1 < words_ ? word_bits_[static_cast<std::size_t>(word)] : next_bit_; }

  static std::uint64_t get(const std::uint64_t* w, Field f) { return (w[f.word] >> f.shift) & f.mask; }
  static void set(std::uint64_t* w, Field f, std::uint64_t v) {
    w[f.word] = (w[f.word] & ~(f.mask << f.shift)) | (v << f.shift);
  }
  template <class T>
  static void get_group(const std::uint64_t* w, const FieldGroup& g, T* out) {
    std::uint64_t v = get(w, g.field);
    for (int i = 0; i < g.count; ++i) {
      out[i] = static_cast<T>(v % g.radix);
      v /= g.radix;
    }
  }
  template <class T>
  static void set_group(std::uint64_t* w, const FieldGroup& g, const T* in) {
    std::uint64_t v = 0;
    for (int i = g.count - 1; i >= 0; --i) v = v * g.radix + in[i];
    set(w, g.field, v);
  }

 private:
  int words_ = 1;
  int next_bit_ = 0;  // in the current word
  std::array<int, kMaxWords> word_bits_{};  // the words before the current one: bits their fields take
  int bits_used_ = 0;
};

}  // namespace morphcheck::model
