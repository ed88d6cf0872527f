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

class StateCodec {
 public:
  /// Adds a field that can hold values 0..max_value; returns it.
  Field add(std::uint64_t max_value);
  /// Words in use; throws std::length_error beyond kMaxWords.
  int words() const { return words_; }
  int bits_used() const { return bits_used_; }

  static std::uint64_t get(const std::uint64_t* w, Field f) { return (w[f.word] >> f.shift) & f.mask; }
  static void set(std::uint64_t* w, Field f, std::uint64_t v) {
    w[f.word] = (w[f.word] & ~(f.mask << f.shift)) | (v << f.shift);
  }

 private:
  int words_ = 1;
  int next_bit_ = 0;  // in the current word
  int bits_used_ = 0;
};

}  // namespace morphcheck::model
