#include "tools/launcher/run_inprocess.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "host/inprocess_host.hpp"
#include "mission/mission_digest.hpp"
#include "tools/summary/summary.hpp"
#include "shoreside/shoreside_apps.hpp"
#include "vehicles/vessel_apps.hpp"

namespace forehand::tools {

void add_mission_apps(host::InProcessHost& h, const mission::Mission& m) {
  h.set_mission_identity(m.id, mission::mission_digest(m));
  h.add_community("shoreside");
  const mission::VesselSpec shore = mission::shoreside_spec(m);
  for (const auto* info : shoreside::mission_shoreside_apps(m)) h.add_app("shoreside", info->make(m, shore));
  for (const auto& v : m.vessels) {
    h.add_community(v.name);
    for (const auto* info : vehicles::vessel_apps(m, v)) h.add_app(v.name, info->make(m, v));
  }
}

nlohmann::json run_inprocess(const mission::Mission& m, const RunDir& dir, const InProcessOptions& opt,
                             const std::function<void(double)>& on_time) {
  host::InProcessHost h(opt.bus);
  h.set_appcast_period(opt.appcast_period);
  add_mission_apps(h, m);
  h.record_logs(dir.logs());
  // Summarised as the logs are written: the same events, without reading hundreds of MB back.
  RunTally tally(m);
  if (!opt.lane.empty()) tally.track_lane(opt.lane_vessel, density::ConvexPolygon(opt.lane));
  if (opt.nav_tracks) tally.keep_nav_tracks();
  h.tap_events([&tally](const std::string& community, const lcm::LogEvent& ev) { tally.add(community, ev); });
  write_mission_as_run(dir, m);
  const auto wall0 = std::chrono::steady_clock::now();
  const bool tty = isatty(fileno(stderr));
  double next_line = 0;
  h.run(m.duration, [&](double t) {
    if (on_time) on_time(t);
    if (!opt.progress) return;
    if (!tty) {  // a log file gets a few whole lines, not carriage returns
      if (t < next_line) return;
      next_line = t + m.duration / 4;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "%s  simulated %6.0f / %.0f s  (%3.0f%%, %.0fx real time)", tty ? "\r" : "", t, m.duration,
                 100.0 * t / m.duration, wall > 0 ? t / wall : 0.0);
    if (!tty) std::fprintf(stderr, "\n");
  });
  h.finish();
  if (opt.progress && tty) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::json s = tally.summary("inprocess", nlohmann::json::array());
  if (opt.nav_tracks) *opt.nav_tracks = tally.take_nav_tracks();
  s["wall_s"] = wall;
  s["sim_seconds_per_wall_second"] = wall > 0 ? m.duration / wall : 0.0;
  write_file_atomically(dir.summary(), s.dump(2) + "\n");
  return s;
}

}  // namespace forehand::tools
