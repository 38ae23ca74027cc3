// forehand-logger: lcm-logger for the launcher, receiving through UdpmSocket (many datagrams per
// system call, no receive thread; lcm_datagram.hpp says why) and writing with LogFileWriter. The
// log is the same format, every event stamped with its wall-clock receive time in microseconds
// as lcm-logger does, and flushed every --flush-interval so live tools read it as it grows.
#include <CLI/CLI.hpp>
#include <poll.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>

#include "app/udpm_socket.hpp"
#include "host/process_host.hpp"
#include "log/log_file_writer.hpp"

namespace {

int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int run(const std::string& url, const std::string& path, int flush_ms) {
  using namespace forehand;
  host::install_stop_handlers();
  app::UdpmSocket socket(url);
  logs::LogFileWriter log(path);
  int64_t events = 0, malformed_reported = 0;
  auto next_flush = std::chrono::steady_clock::now() + std::chrono::milliseconds(flush_ms);
  const app::UdpmSocket::OnMessage write = [&](const app::LcmMessage& m) {
    log.write(events++, wall_utime(), m.channel, m.data, static_cast<int32_t>(m.size));
  };
  while (!host::stop_requested()) {
    pollfd p{socket.fd(), POLLIN, 0};
    const int ready = ::poll(&p, 1, flush_ms);
    if (ready < 0 && errno != EINTR) throw std::runtime_error(url + ": waiting failed: " + std::strerror(errno));
    if (ready > 0 && socket.receive(write) < 0) throw std::runtime_error(url + ": receiving failed: " + std::strerror(errno));
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_flush) {
      log.flush();
      next_flush = now + std::chrono::milliseconds(flush_ms);
      if (socket.datagrams().malformed() > malformed_reported) {
        std::cerr << "forehand-logger: " << socket.datagrams().malformed() - malformed_reported << " datagram(s) on " << url
                  << " not logged, not LCM's (last: " << socket.datagrams().last_error() << ")\n";
        malformed_reported = socket.datagrams().malformed();
      }
    }
  }
  log.flush();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Log every message of one LCM udpm bus to an LCM log file (lcm-logger's format), as forehand launch does per community"};
  std::string url, path;
  int flush_ms = 200;
  cli.add_option("--lcm-url", url, "the bus, udpm://GROUP:PORT?ttl=0[&recv_buf_size=BYTES]")->required();
  cli.add_option("--flush-interval", flush_ms, "milliseconds between writes to the file")->check(CLI::Range(1, 60000));
  cli.add_option("file", path, "log file to write (replaced when it exists)")->required();
  cli.footer(
      "Stops at SIGINT or SIGTERM after writing what it received.\n"
      "Example:\n  forehand-logger --lcm-url 'udpm://239.255.76.67:7667?ttl=0' run/logs/abe.lcmlog\n"
      "Exit codes: 0 stopped, 1 the bus or the file failed, 2 bad arguments.");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run(url, path, flush_ms);
  } catch (const std::exception& e) {
    std::cerr << "forehand-logger: " << e.what() << "\n";
    return 1;
  }
}
