#pragma once
// Writes an LCM log file (the lcm-logger format that lcm::LogFile writes and LogReader reads),
// byte for byte what lcm::LogFile would write for the same events.
//
// Why not lcm::LogFile: it writes each event in seven fwrite calls, which is a tenth of a batch
// run's CPU (millions of small events per run). This writer copies each event's header, channel
// and data into one large buffer of its own and writes the buffer with one write when full.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace forehand::logs {

class LogFileWriter {
 public:
  /// Creates (truncates) `path`. Throws std::runtime_error naming the path when it cannot.
  /// `buffer_bytes`: how much is gathered before each write (an event larger than it is
  /// written on its own).
  explicit LogFileWriter(const std::filesystem::path& path, size_t buffer_bytes = size_t{1} << 20);
  ~LogFileWriter();  // flushes; a failure there is reported on stderr (a destructor cannot throw)
  LogFileWriter(const LogFileWriter&) = delete;
  LogFileWriter& operator=(const LogFileWriter&) = delete;

  /// Appends one event. Throws std::invalid_argument for a channel lcm::LogFile would refuse
  /// (empty, or 1000 bytes or more: unreadable to LCM and LogReader) and std::runtime_error naming the
  /// path when the file cannot be written.
  void write(int64_t eventnum, int64_t utime, std::string_view channel, const void* data, int32_t size);
  /// Writes what is buffered to the file (and the file's own buffers to the kernel).
  void flush();

  const std::filesystem::path& path() const { return path_; }

 private:
  void write_out(const void* bytes, size_t n);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  // Not zeroed (no vector), so a short run's logs touch only the pages they fill.
  std::unique_ptr<unsigned char[]> buffer_;
  size_t capacity_ = 0;
  size_t used_ = 0;
};

}  // namespace forehand::logs
