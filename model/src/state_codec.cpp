#include "morphcheck/model/state_codec.hpp"

#include <bit>
#include <stdexcept>

namespace morphcheck::model {

Field StateCodec::add(std::uint64_t max_value) {
  const int width = max_value == 0 ? 0 : static_cast<int>(std::bit_width(max_value));
  // The last word's top bit belongs to the engine, so a word holds 63 bits.
  if (next_bit_ + width > 63) {
    if (words_ < kMaxWords) word_bits_[static_cast<std::size_t>(words_ - 1)] = next_bit_;
    ++words_;
    next_bit_ = 0;
  }
  if (words_ > kMaxWords) throw std::length_error("state does not fit in the supported state vector size");
  Field f{static_cast<std::uint8_t>(words_ - 1), static_cast<std::uint8_t>(next_bit_),
          width == 0 ? 0 : (~std::uint64_t{0} >> (64 - width))};
  next_bit_ += width;
  bits_used_ += width;
  return f;
}

FieldGroup StateCodec::add_group(std::uint64_t radix, int count) {
  std::uint64_t max = 1;
  for (int i = 0; i < count; ++i) {
    if (max > (~std::uint64_t{0} >> 1) / radix) throw std::length_error("a field group does not fit in a word");
    max *= radix;
  }
  return FieldGroup{add(max - 1), radix, count};
}

}  // namespace morphcheck::model
