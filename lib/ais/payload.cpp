#include "ais/payload.hpp"

namespace forehand::ais {

namespace {
// 255 for characters outside the armour alphabet.
constexpr std::array<uint8_t, 256> make_table() {
  std::array<uint8_t, 256> t{};
  for (auto& v : t) v = 255;
  for (int c = '0'; c <= 'W'; ++c) t[c] = static_cast<uint8_t>(c - 48);
  for (int c = '`'; c <= 'w'; ++c) t[c] = static_cast<uint8_t>(c - 56);
  return t;
}
constexpr std::array<uint8_t, 256> kArmour = make_table();
}  // namespace

bool Payload::append(std::string_view armoured) {
  if (size_ + armoured.size() > kMaxChars) return false;
  for (const char ch : armoured) {
    const uint8_t v = kArmour[static_cast<unsigned char>(ch)];
    if (v == 255) return false;
    six_[size_++] = v;
  }
  return true;
}

uint32_t Payload::u(size_t start, int len) const {
  // Gather the 6-bit characters covering [start, start + len) into one 64-bit word.
  const size_t first = start / 6, last = (start + static_cast<size_t>(len) - 1) / 6;
  uint64_t acc = 0;
  for (size_t i = first; i <= last; ++i) acc = (acc << 6) | (i < size_ ? six_[i] : 0u);
  const size_t end_bit = (last + 1) * 6;  // bit index just past the gathered characters
  acc >>= end_bit - (start + static_cast<size_t>(len));
  const uint64_t mask = (uint64_t{1} << len) - 1;
  uint32_t v = static_cast<uint32_t>(acc & mask);
  // Bits beyond the payload's real end (its fill bits included) read as 0.
  const size_t n = bits();
  if (start + static_cast<size_t>(len) > n) {
    if (start >= n) return 0;
    const int keep = static_cast<int>(n - start);
    v &= static_cast<uint32_t>(((uint64_t{1} << keep) - 1) << (len - keep));
  }
  return v;
}

int32_t Payload::s(size_t start, int len) const {
  const uint32_t v = u(start, len);
  const uint32_t sign = uint32_t{1} << (len - 1);
  return static_cast<int32_t>(static_cast<int64_t>(v ^ sign) - static_cast<int64_t>(sign));
}

std::optional<std::string> Payload::text(size_t start, int chars) const {
  std::string out;
  out.reserve(static_cast<size_t>(chars));
  for (int i = 0; i < chars; ++i) {
    const uint32_t c = u(start + 6 * static_cast<size_t>(i), 6);
    out.push_back(static_cast<char>(c < 32 ? c + 64 : c));
  }
  while (!out.empty() && (out.back() == '@' || out.back() == ' ')) out.pop_back();
  if (out.empty()) return std::nullopt;
  return out;
}

}  // namespace forehand::ais
