#pragma once
// The 6-bit "armoured" payload of an !AIVDM sentence as a bit string (ITU-R M.1371, IEC 61162-1).
// Fixed capacity and no allocation: decoding millions of sentences a second is the point.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace forehand::ais {

class Payload {
 public:
  /// Longest payload kept: five 82-character fragments' worth of 6-bit characters.
  static constexpr size_t kMaxChars = 5 * 82;

  /// Appends armoured characters ('0'..'W', '`'..'w'); false for any other character or when full.
  bool append(std::string_view armoured);
  /// Drops the last `fill_bits` (0..5) padding bits of the final fragment.
  void set_fill(int fill_bits) { fill_ = fill_bits; }
  void clear() { size_ = 0, fill_ = 0; }

  size_t bits() const { return size_ * 6 - static_cast<size_t>(fill_); }
  /// Unsigned field of `len` (1..32) bits from bit `start`; bits past the end read as 0.
  uint32_t u(size_t start, int len) const;
  /// Two's-complement signed field.
  int32_t s(size_t start, int len) const;
  /// `chars` 6-bit ASCII characters from `start`, trailing '@' and spaces removed; nullopt when empty.
  std::optional<std::string> text(size_t start, int chars) const;

 private:
  std::array<uint8_t, kMaxChars> six_{};
  size_t size_ = 0;
  int fill_ = 0;
};

}  // namespace forehand::ais
