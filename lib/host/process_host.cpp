#include "host/process_host.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <poll.h>
#include <thread>

#include "app/lcm_bus.hpp"
#include "app/udpm_bus.hpp"
#include "host/appcast.hpp"
#include "log/log_reader.hpp"

namespace forehand::host {

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop.load(); }

bool preflight_udpm(const std::string& url, std::string& error) {
  // LCM's udpm provider runs a multicast self-test while it opens; without a route it fails
  // and good() is false (PLATFORM.md) - we turn that into the fix instead of a silent bus.
  lcm::LCM probe(url);
  if (probe.good()) return true;
  error = udpm_failure_message(url);
  return false;
}

std::string udpm_failure_message(const std::string& url) {
  return "cannot open LCM bus " + url +
          ": multicast is not routed on this host. Fix: ip link set lo up && ip route add 224.0.0.0/4 dev lo"
          " (needs root or CAP_NET_ADMIN; 'scripts/setup.sh' does it when it may)";
}

ResumeResult resume_from_run_log(app::App& a, const std::string& log_path) {
  ResumeResult out;
  const std::vector<std::string> channels = a.resume_channels();
  if (channels.empty()) return out;
  logs::LogReader log(log_path);
  if (!log.is_open()) return out;  // a run that has logged nothing yet: nothing to resume
  while (const lcm::LogEvent* ev = log.next()) {
    if (std::find(channels.begin(), channels.end(), ev->channel) == channels.end()) continue;
    if (a.resume(ev->channel, static_cast<const uint8_t*>(ev->data), ev->datalen)) {
      ++out.resumed;
    } else {
      ++out.undecodable;
    }
  }
  // A live log's last event may be half written: that is its end for us, not damage to report.
  if (log.damage() && log.damage()->offset + 4096 < log.size()) out.warning = log.damage_warning();
  return out;
}

bool uses_liblcm_receiver() {
  const char* r = std::getenv("FOREHAND_RECEIVER");
  return r && std::string(r) == "liblcm";
}

int run_process(app::App& a, const ProcessOptions& opt) {
  install_stop_handlers();
  lcm::LCM lcm(opt.url);
  if (!lcm.good()) {
    std::cerr << "forehand-" << a.kind() << ": " << udpm_failure_message(opt.url) << "\n";
    return kExitBus;
  }
  const clock::WarpClock clk = opt.clock;
  // FOREHAND_RECEIVER=liblcm keeps liblcm's own receiver, only to measure UdpmBus against
  // (scripts/bench_fleet.sh, scripts/profile_fleet.sh), as --bus memq is for the LocalBus.
  const bool use_liblcm = uses_liblcm_receiver();
  std::unique_ptr<app::UdpmBus> own;
  std::unique_ptr<app::LcmBus> theirs;
  try {
    if (use_liblcm) theirs = std::make_unique<app::LcmBus>(lcm, opt.community);
    else own = std::make_unique<app::UdpmBus>(lcm, opt.url, opt.community);
  } catch (const std::exception& e) {
    std::cerr << "forehand-" << a.kind() << ": " << e.what() << "\n";
    return kExitBus;
  }
  app::Bus& bus = own ? static_cast<app::Bus&>(*own) : *theirs;
  bus.set_clock([clk] { return clk.now(); });
  a.attach(bus);
  Sender sender = opt.sender;
  if (sender.source.empty()) sender.source = this_process_source();
  if (!opt.run_dir.empty()) {
    // The run directory's layout (tools/rundir's RunDir::log_of); lib/ does not depend on tools/.
    const std::string log_path = opt.run_dir + "/logs/" + opt.community + ".lcmlog";
    const ResumeResult r = resume_from_run_log(a, log_path);
    if (r.resumed || r.undecodable) {
      std::cerr << "forehand-" << a.kind() << ": resumed from " << log_path << ": " << r.resumed << " message(s)";
      if (r.undecodable) std::cerr << ", " << r.undecodable << " undecodable (skipped)";
      std::cerr << "\n";
    }
    if (!r.warning.empty()) std::cerr << "forehand-" << a.kind() << ": " << r.warning << "\n";
  }

  const double period = 1.0 / a.rate_hz();
  AppStats stats;
  double now = clk.now();
  // Start on the shared grid of iteration times so every run of the same mission lines up.
  double next_iterate = std::max(0.0, std::ceil(now / period) * period);
  const double cast_period = appcast_period(clk.warp);
  double next_appcast = std::max(cast_period, std::ceil(now / cast_period) * cast_period);
  stats.last_report_time = std::max(0.0, now);
  int64_t malformed_reported = 0;

  while (!stop_requested()) {
    now = clk.now();
    if (now >= opt.duration) break;
    if (now >= next_iterate) {
      a.iterate(now);
      ++stats.iterations;
      next_iterate += period;
      // Fell behind by more than a period (CPU starved): skip missed ticks rather than burst.
      if (next_iterate <= now) next_iterate = std::ceil(now / period) * period + period;
    }
    if (now >= next_appcast) {
      bus.publish("APPCAST", make_appcast(a, bus, now, stats, sender, cast_period));
      next_appcast += cast_period;
      if (next_appcast <= now) next_appcast = std::ceil(now / cast_period) * cast_period + cast_period;
    }
    const double wake = clk.wall_at(std::min({next_iterate, next_appcast, opt.duration}));
    // Wait on the bus with nanosecond resolution: at warp 20 a 20 Hz app has a 2.5 ms period,
    // and LCM's whole-millisecond handleTimeout would lose a tick in three.
    const double wait_s = std::clamp(wake - clock::WarpClock::wall_now(), 0.0, 0.1);  // >= 10 Hz to notice signals
    timespec ts{static_cast<time_t>(wait_s), static_cast<long>((wait_s - std::floor(wait_s)) * 1e9)};
    pollfd pfd{own ? own->fd() : lcm.getFileno(), POLLIN, 0};
    const int ready = ppoll(&pfd, 1, &ts, nullptr);
    if (ready < 0 && errno != EINTR) {
      std::cerr << "forehand-" << a.kind() << ": waiting on " << opt.url << " failed\n";
      break;
    }
    // Every datagram waiting, in a few recvmmsg calls (udpm_bus.hpp): per message this costs a
    // fraction of liblcm's receive thread and pipe. (liblcm: one message per wake.)
    if (ready > 0 && (own ? own->receive() : lcm.handle()) < 0) {
      std::cerr << "forehand-" << a.kind() << ": receiving on " << opt.url << " failed: " << std::strerror(errno) << "\n";
      break;
    }
    if (own && own->datagrams().malformed() > malformed_reported) {
      std::cerr << "forehand-" << a.kind() << ": " << own->datagrams().malformed() - malformed_reported << " datagram(s) on "
                << opt.url << " dropped, not LCM's (last: " << own->datagrams().last_error() << ")\n";
      malformed_reported = own->datagrams().malformed();
    }
  }
  a.finish(clk.now());
  return kExitOk;
}

}  // namespace forehand::host
