#include "tools/colregs/colregs_tracks.hpp"

#include <fhmsg/nav_t.hpp>
#include <fhmsg/node_report_t.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "log/log_reader.hpp"

namespace forehand::tools::colregs {

namespace fs = std::filesystem;
using forehand::colregs::TrackPoint;

namespace {

// Counts of messages that could not be used, for one warning per log.
struct Dropped {
  int64_t garbled = 0, non_finite = 0;
};

// Feeds every intact event of a log to `on_event` and stops at the first damage (the samples before
// it are kept, as every tool on tools/logs does). Returns false when the log cannot be read at all;
// `if_unreadable` then says what is done instead.
template <class OnEvent>
bool read_log(const fs::path& path, RunTracks& out, const std::string& if_unreadable, OnEvent on_event) {
  logs::LogReader log(path);
  while (const lcm::LogEvent* ev = log.next()) on_event(*ev);
  if (!log.readable()) {
    out.warnings.push_back(log.unreadable_reason() + if_unreadable);
    return false;
  }
  if (log.damage()) out.warnings.push_back(log.damage_warning());
  return true;
}

// A logged pose of a vessel: dropped (counted) when the message is garbled or a value is not finite.
template <class Msg>
void add_sample(const lcm::LogEvent& ev, std::map<std::string, std::vector<TrackPoint>>& wanted, Dropped& d) {
  Msg m;
  if (!logs::decode_event(ev, m)) {
    ++d.garbled;
    return;
  }
  const auto it = wanted.find(m.name);
  if (it == wanted.end()) return;
  const TrackPoint p{static_cast<double>(m.utime) * 1e-6, m.x, m.y, m.heading, m.speed};
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading) || !std::isfinite(p.speed)) {
    ++d.non_finite;
    return;
  }
  it->second.push_back(p);
}

void warn_dropped(const fs::path& log, const char* what, const Dropped& d, RunTracks& out) {
  if (d.garbled) out.warnings.push_back(log.string() + ": " + std::to_string(d.garbled) + " message(s) could not be decoded (skipped)");
  if (d.non_finite) {
    out.warnings.push_back(log.string() + ": " + std::to_string(d.non_finite) + " " + what +
                           " message(s) with a non-finite position, heading or speed (skipped)");
  }
}

std::vector<std::string> vessel_names(const fs::path& run_dir, RunTracks& out) {
  std::vector<std::string> names;
  const fs::path file = run_dir / "mission.yaml";
  if (fs::exists(file)) {
    try {
      out.mission = mission::load_mission(file.string());
      for (const auto& v : out.mission->vessels) names.push_back(v.name);
      return names;
    } catch (const std::exception& e) {
      out.warnings.push_back(std::string(e.what()) + "; vessels taken from the log file names");
    }
  } else {
    out.warnings.push_back(file.string() + ": missing; vessels taken from the log file names");
  }
  std::error_code ec;
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(run_dir / "logs", ec))
    if (e.path().extension() == ".lcmlog" && e.path().stem() != "shoreside") found.insert(e.path().stem().string());
  return {found.begin(), found.end()};
}

}  // namespace

RunTracks read_run_tracks(const fs::path& run_dir) {
  RunTracks out;
  if (!fs::is_directory(run_dir)) {
    out.error = run_dir.string() + (fs::exists(run_dir) ? ": not a directory" : ": no such directory") +
                "; give a run directory written by forehand run or forehand launch";
    return out;
  }
  const fs::path logs = run_dir / "logs";
  if (!fs::exists(run_dir / "mission.yaml") && !fs::is_directory(logs)) {
    out.error = run_dir.string() + ": not a run directory (no mission.yaml and no logs/)";
    return out;
  }
  std::map<std::string, std::vector<TrackPoint>> from_nav, from_reports;
  for (const auto& name : vessel_names(run_dir, out)) {
    std::map<std::string, std::vector<TrackPoint>> one{{name, {}}};
    const fs::path log = logs / (name + ".lcmlog");
    Dropped d;
    read_log(log, out, "; " + name + "'s track is taken from the shoreside's NODE_REPORTs", [&](const lcm::LogEvent& ev) {
      if (ev.channel == "NAV") add_sample<fhmsg::nav_t>(ev, one, d);
    });
    warn_dropped(log, "NAV", d, out);
    if (one[name].empty()) {
      from_reports[name];
    } else {
      from_nav[name] = std::move(one[name]);
    }
  }
  if (!from_reports.empty()) {
    const fs::path log = logs / "shoreside.lcmlog";
    Dropped d;
    read_log(log, out, "", [&](const lcm::LogEvent& ev) {
      if (ev.channel == "NODE_REPORT") add_sample<fhmsg::node_report_t>(ev, from_reports, d);
    });
    warn_dropped(log, "NODE_REPORT", d, out);
  }
  using Source = std::pair<std::map<std::string, std::vector<TrackPoint>>*, const char*>;
  for (const auto& [from, label] : {Source{&from_nav, "NAV"}, Source{&from_reports, "NODE_REPORT"}}) {
    for (auto& [name, track] : *from) {
      if (track.empty()) {
        out.warnings.push_back(run_dir.string() + ": no NAV or NODE_REPORT of " + name + " in the logs (not evaluated)");
        continue;
      }
      geom::sort_unique_by_time(track);
      out.source[name] = label;
      out.tracks[name] = std::move(track);
    }
  }
  if (out.tracks.empty()) out.error = run_dir.string() + ": no vessel track in its logs (no NAV, no NODE_REPORT)";
  return out;
}

}  // namespace forehand::tools::colregs
