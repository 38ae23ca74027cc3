#include "log/log_file_writer.hpp"
#include "log/log_format.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace forehand::logs {

namespace {

using format::kHeaderBytes;
using format::kSyncWord;
constexpr size_t kMaxChannelLength = format::kMaxChannelBytes;

unsigned char* put_big_endian(unsigned char* p, uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i) {
    p[i] = static_cast<unsigned char>(v & 0xFF);
    v >>= 8;
  }
  return p + n;
}

}  // namespace

LogFileWriter::LogFileWriter(const std::filesystem::path& path, size_t buffer_bytes)
    : path_(path), capacity_(std::max(buffer_bytes, kHeaderBytes + kMaxChannelLength)) {
  buffer_.reset(new unsigned char[capacity_]);
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write log file " + path_.string() + ": " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IONBF, 0);  // the buffer here is the only one
}

LogFileWriter::~LogFileWriter() {
  try {
    flush();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
  std::fclose(file_);
}

void LogFileWriter::write(int64_t eventnum, int64_t utime, std::string_view channel, const void* data, int32_t size) {
  if (channel.empty() || channel.size() > kMaxChannelLength) {
    throw std::invalid_argument(path_.string() + ": channel name of " + std::to_string(channel.size()) +
                                " bytes (an LCM log takes 1 to 999)");
  }
  if (size < 0) throw std::invalid_argument(path_.string() + ": negative message size on channel " + std::string(channel));
  const size_t head = kHeaderBytes + channel.size();
  const size_t whole = head + static_cast<size_t>(size);
  if (used_ + whole > capacity_) flush();
  unsigned char* p = buffer_.get() + used_;
  p = put_big_endian(p, kSyncWord, 4);
  p = put_big_endian(p, static_cast<uint64_t>(eventnum), 8);
  p = put_big_endian(p, static_cast<uint64_t>(utime), 8);
  p = put_big_endian(p, channel.size(), 4);
  p = put_big_endian(p, static_cast<uint32_t>(size), 4);
  std::memcpy(p, channel.data(), channel.size());
  if (whole <= capacity_) {
    if (size > 0) std::memcpy(p + channel.size(), data, static_cast<size_t>(size));
    used_ += whole;
    return;
  }
  // Larger than the buffer: the header now, the data straight from the caller.
  used_ += head;
  flush();
  write_out(data, static_cast<size_t>(size));
}

void LogFileWriter::flush() {
  const size_t n = used_;
  used_ = 0;  // what failed to be written is not tried again (by the destructor)
  write_out(buffer_.get(), n);
}

void LogFileWriter::write_out(const void* bytes, size_t n) {
  if (n > 0 && std::fwrite(bytes, 1, n, file_) != n) {
    throw std::runtime_error("cannot write log file " + path_.string() + ": " + std::strerror(errno));
  }
}

}  // namespace forehand::logs
