#include "host/appcast.hpp"

#include <unistd.h>

#include <algorithm>

#include "clock/clock.hpp"

namespace forehand::host {

std::string this_process_source() {
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  return std::string(host[0] ? host : "localhost") + ":" + std::to_string(getpid());
}

double appcast_period(double warp) { return kAppcastPeriod * std::max(1.0, warp); }

fhmsg::appcast_t make_appcast(const app::App& a, const app::Bus& bus, double now, AppStats& stats, const Sender& sender,
                              double period) {
  app::Report r;
  a.report(r);
  for (const auto& [channel, count] : bus.garbled_by_channel()) {
    r.warnings.push_back(std::to_string(count) + " garbled message(s) dropped on " + channel);
  }
  fhmsg::appcast_t m;
  m.utime = clock::to_utime(now);
  m.app = a.kind();
  m.node = a.node();
  m.community = bus.community();
  m.mission_id = sender.mission_id;
  m.mission_digest = sender.mission_digest;
  m.source = sender.source;
  m.rate_hz = a.rate_hz();
  const double span = now - stats.last_report_time;
  m.measured_hz = span > 0 ? static_cast<double>(stats.iterations - stats.iterations_at_last_report) / span : 0.0;
  stats.iterations_at_last_report = stats.iterations;
  stats.last_report_time = now;
  m.period = period;
  m.iterations = stats.iterations;
  m.messages_in = bus.messages_in();
  m.garbled = bus.garbled();
  m.lines = r.lines;
  m.num_lines = static_cast<int32_t>(m.lines.size());
  m.warnings = r.warnings;
  m.num_warnings = static_cast<int32_t>(m.warnings.size());
  return m;
}

}  // namespace forehand::host
