#include "shoreside/ais/ais_app.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "clock/clock.hpp"
#include "mission/yaml_fields.hpp"

namespace forehand::shoreside {

namespace fs = std::filesystem;

namespace {
fs::path traffic_path(const mission::Mission& m, const TrafficConfig& c) {
  const fs::path p(c.file);
  return p.is_absolute() ? p : fs::path(m.file).parent_path() / p;
}
}  // namespace

TrafficConfig read_traffic_config(const mission::Mission& m) {
  const YAML::Node block = m.root["traffic"];
  if (!block || block.IsNull()) return {};
  TrafficConfig c;
  mission::read_block(block, m.file, "traffic", c);
  mission::YamlReader r(block, m.file, "traffic");
  if (c.file.empty()) r.fail(block, "file", "no traffic file", "a path to an AIS recording or a forehand traffic file");
  std::error_code ec;
  if (!fs::is_regular_file(traffic_path(m, c), ec)) {
    r.fail(block["file"], "file", "no file " + traffic_path(m, c).string(), "a path relative to the mission file's folder");
  }
  if (!c.start.empty() && !ais::parse_iso_utc(c.start)) {
    r.fail(block["start"], "start", "'" + c.start + "' is not a UTC time", "YYYY-MM-DDTHH:MM:SSZ, or leave it out for the first report");
  }
  for (const auto& v : m.vessels) {
    if (v.name.rfind(c.prefix, 0) == 0) {
      r.fail(block["prefix"], "prefix", "vessel '" + v.name + "' starts with the contacts' prefix '" + c.prefix + "'",
             "a prefix no vessel name starts with");
    }
  }
  c.present = true;
  return c;
}

std::string recorded_prefix(const mission::Mission& m) {
  const YAML::Node block = m.root["traffic"];
  if (!block || block.IsNull()) return "";
  TrafficConfig c;
  mission::read_block(block, m.file, "traffic", c);
  return c.prefix;
}

ais::Traffic load_mission_traffic(const mission::Mission& m, const TrafficConfig& c, ais::DecodeStats& stats) {
  const YAML::Node block = m.root["traffic"];
  std::optional<ais::LatLon> origin;
  if (m.origin) origin = ais::LatLon{m.origin->lat, m.origin->lon};
  try {
    return ais::load_traffic(traffic_path(m, c).string(), origin, stats);
  } catch (const std::exception& e) {
    mission::YamlReader(block, m.file, "traffic").fail(block["file"], "file", e.what(), "an AIS recording or a forehand traffic file");
  }
}

AisApp::AisApp(TrafficConfig config, ais::Traffic traffic, ais::DecodeStats stats)
    : App("shoreside"), config_(std::move(config)), traffic_(std::move(traffic)), stats_(std::move(stats)) {
  params_.max_interpolation_gap = config_.max_interpolation_gap;
  params_.dead_reckon_limit = config_.dead_reckon_limit;
  t0_ = config_.start.empty() ? traffic_.t0 : ais::parse_iso_utc(config_.start).value_or(traffic_.t0);
  ships_.resize(traffic_.tracks.size());
  for (size_t i = 0; i < ships_.size(); ++i) ships_[i].name = config_.prefix + std::to_string(traffic_.tracks[i].mmsi);
  msg_.type = config_.type;
  msg_.group = config_.group;
  msg_.allstop = "clear";
}

void AisApp::iterate(double now) {
  now_ = now;
  const double t = t0_ + now;
  active_ = dead_reckoned_ = 0;
  msg_.utime = clock::to_utime(now);
  for (size_t i = 0; i < ships_.size(); ++i) {
    Ship& s = ships_[i];
    const ais::Track& tr = traffic_.tracks[i];
    const auto st = ais::state_at(tr, t, params_, &s.cursor);
    if (!st) {
      if (s.active) ++dropped_;  // fell silent (or its recording ended)
      s.active = false;
      continue;
    }
    if (!s.active) ++appeared_;
    s.active = true;
    ++active_;
    if (st->dead_reckoned) ++dead_reckoned_;
    msg_.name = s.name;
    msg_.x = st->x;
    msg_.y = st->y;
    msg_.heading = st->heading;
    msg_.speed = st->speed;
    msg_.length = tr.length_m.value_or(config_.default_length);
    msg_.mode = st->dead_reckoned ? "AIS:DEAD-RECKONED" : "AIS";
    msg_.index = s.index++;
    bus().publish("NODE_REPORT", msg_);
    ++published_;
  }
}

void AisApp::report(app::Report& out) const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "traffic %s: %zu ships, %zu fixes, recording %s + %.0f s", config_.file.c_str(), traffic_.tracks.size(),
                traffic_.fixes(), ais::format_iso_utc(t0_).c_str(), now_);
  out.lines.push_back(buf);
  std::snprintf(buf, sizeof buf, "  now %zu present (%zu dead-reckoned); %zu appeared, %zu dropped silent; %llu node reports", active_,
                dead_reckoned_, appeared_, dropped_, static_cast<unsigned long long>(published_));
  out.lines.push_back(buf);
  if (stats_.bad) {
    out.warnings.push_back(std::to_string(stats_.bad) + " bad line(s) in the recording (first at line " +
                           std::to_string(stats_.bad_lines.empty() ? 0 : stats_.bad_lines[0].line) + "); see forehand ais info");
  }
  if (traffic_.t1 + config_.dead_reckon_limit < t0_ + now_) out.warnings.push_back("the recording has ended: no more traffic");
}

const app::AppInfo& AisApp::info() {
  static const app::AppInfo i{
      "ais",
      "no MOOS-IvP counterpart",
      "recorded AIS traffic replayed as contacts: node reports interpolated, dead-reckoned across gaps, silent ships dropped",
      {},
      {{"NODE_REPORT", "fhmsg.node_report_t", "each recorded ship present at the mission time", "name=ais_219000873 group=contacts type=ship mode=AIS"}},
      [](std::ostream& os) {
        os << "origin: {lat: 55.70, lon: 12.60}   # top level: local (0, 0)\n"
              "traffic:                          # top level of the mission file\n";
        TrafficConfig c;
        c.file = "lane_traffic.csv";
        mission::print_example(os, 2, c);
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        const TrafficConfig c = read_traffic_config(m);
        ais::DecodeStats stats;
        ais::Traffic t = load_mission_traffic(m, c, stats);
        return std::make_unique<AisApp>(c, std::move(t), std::move(stats));
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
