#include "app/lcm_datagram.hpp"

#include <algorithm>
#include <cstring>

namespace forehand::app {

namespace {

constexpr uint32_t kShortMagic = 0x4c433032;  // "LC02"
constexpr uint32_t kFragmentMagic = 0x4c433033;  // "LC03"
constexpr size_t kShortHeader = 8;
constexpr size_t kFragmentHeader = 20;

uint32_t u32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t u16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

// The NUL-terminated channel at the start of [p, p + n): its length, or npos when there is no NUL
// within the limit or the name is empty.
size_t channel_length(const uint8_t* p, size_t n) {
  const size_t limit = std::min(n, LcmReassembler::kMaxChannel + 1);
  const void* nul = std::memchr(p, 0, limit);
  if (!nul) return std::string_view::npos;
  const size_t len = static_cast<size_t>(static_cast<const uint8_t*>(nul) - p);
  return len == 0 ? std::string_view::npos : len;
}

}  // namespace

bool LcmReassembler::reject(std::string why) {
  ++malformed_;
  last_error_ = std::move(why);
  return false;
}

bool LcmReassembler::add(uint64_t sender, const uint8_t* d, size_t n, LcmMessage& out) {
  if (n < kShortHeader) return reject("datagram of " + std::to_string(n) + " bytes, shorter than an LCM header");
  const uint32_t magic = u32(d);
  if (magic == kFragmentMagic) return add_fragment(sender, d, n, out);
  if (magic != kShortMagic) return reject("not an LCM datagram (magic " + std::to_string(magic) + ")");
  const size_t len = channel_length(d + kShortHeader, n - kShortHeader);
  if (len == std::string_view::npos) return reject("LC02 without a channel name ending in NUL");
  out.channel = std::string_view(reinterpret_cast<const char*>(d + kShortHeader), len);
  out.data = d + kShortHeader + len + 1;
  out.size = n - kShortHeader - len - 1;
  return true;
}

bool LcmReassembler::add_fragment(uint64_t sender, const uint8_t* d, size_t n, LcmMessage& out) {
  if (n < kFragmentHeader) return reject("LC03 datagram of " + std::to_string(n) + " bytes, shorter than its header");
  const uint32_t sequence = u32(d + 4);
  const uint32_t size = u32(d + 8);
  const uint32_t offset = u32(d + 12);
  const uint16_t number = u16(d + 16);
  const uint16_t count = u16(d + 18);
  if (count == 0 || number >= count) {
    return reject("LC03 fragment " + std::to_string(number) + " of " + std::to_string(count));
  }
  if (size > kMaxPayload) return reject("LC03 payload of " + std::to_string(size) + " bytes (at most 64 MiB taken)");
  const uint8_t* body = d + kFragmentHeader;
  size_t body_size = n - kFragmentHeader;
  std::string_view channel;
  if (number == 0) {
    const size_t len = channel_length(body, body_size);
    if (len == std::string_view::npos) return reject("LC03 fragment 0 without a channel name ending in NUL");
    channel = std::string_view(reinterpret_cast<const char*>(body), len);
    body += len + 1;
    body_size -= len + 1;
  }
  if (offset > size || body_size > size - offset) {
    return reject("LC03 fragment " + std::to_string(number) + " at byte " + std::to_string(offset) + " + " +
                  std::to_string(body_size) + " beyond its payload of " + std::to_string(size));
  }

  auto it = partial_.find(sender);
  if (it != partial_.end() && it->second.sequence != sequence) {
    ++unfinished_;
    partial_.erase(it);
    it = partial_.end();
  }
  if (it == partial_.end()) {
    Partial p;
    p.sequence = sequence;
    p.size = size;
    p.fragments = count;
    p.data.resize(size);
    p.have.assign(count, false);
    it = partial_.emplace(sender, std::move(p)).first;
  }
  Partial& p = it->second;
  if (p.size != size || p.fragments != count) {
    partial_.erase(it);
    return reject("LC03 fragment " + std::to_string(number) + " disagrees with fragment sizes of message " +
                  std::to_string(sequence));
  }
  if (p.have[number]) return false;  // a repeated fragment: nothing new
  p.have[number] = true;
  ++p.received;
  if (number == 0) p.channel.assign(channel);
  if (body_size > 0) std::memcpy(p.data.data() + offset, body, body_size);
  if (p.received < p.fragments) return false;
  done_ = std::move(p.data);
  done_channel_ = std::move(p.channel);
  partial_.erase(it);
  out.channel = done_channel_;
  out.data = done_.data();
  out.size = done_.size();
  return true;
}

}  // namespace forehand::app
