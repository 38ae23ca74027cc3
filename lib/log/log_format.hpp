#pragma once
// The lcm-logger event framing that LogReader reads and LogFileWriter writes: sync word, event
// number, timestamp, channel and data lengths, all big-endian, then the channel and the data.

#include <cstddef>
#include <cstdint>

namespace forehand::logs::format {

constexpr uint32_t kSyncWord = 0xEDA1DA01;
constexpr size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
// Channel names of 1 to 999 bytes: LCM's log reader (and LogReader) refuse 1000 and more.
constexpr size_t kMaxChannelBytes = 999;

}  // namespace forehand::logs::format
