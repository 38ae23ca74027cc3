#pragma once
// forehand-ais: recorded AIS traffic replayed as contacts. The mission's `traffic:` block names a
// recording (NMEA, MarineCadastre or Danish CSV) or a traffic file from `forehand ais import`;
// at each iteration every recorded ship present at that recording time (`start` + mission time)
// is published as a NODE_REPORT on the shoreside bus: interpolated between its reports,
// dead-reckoned across a gap up to `dead_reckon_limit`, dropped once silent longer. The comms
// relay, the collision detector and the viewer then treat it like any vessel. Positions are about
// the mission's `origin:` (the traffic's own origin when the mission has none).
//
//   origin: {lat: 55.70, lon: 12.60}
//   traffic: {file: lane_traffic.csv, group: contacts}

#include <fhmsg/node_report_t.hpp>

#include <map>
#include <string>
#include <vector>

#include "ais/traffic.hpp"
#include "app/app.hpp"

namespace forehand::shoreside {

struct TrafficConfig {
  std::string file;                    // relative to the mission file's folder
  std::string start;                   // recording time (UTC, 2024-05-01T10:00:00Z) at mission time 0; "" = first report
  double max_interpolation_gap = 120;  // s
  double dead_reckon_limit = 60;       // s
  double rate = 2;                     // node reports a second per ship (the vessels' report_rate)
  std::string group = "contacts";
  std::string type = "ship";
  std::string prefix = "ais_";         // contact names: prefix + MMSI
  double default_length = 20;          // m, for ships whose recording gives none
  bool present = false;                // the mission has a traffic: block
};

template <class V>
void visit(V& v, TrafficConfig& c) {
  using mission::Limits;
  v("file", c.file, "AIS recording (NMEA, MarineCadastre or Danish CSV) or forehand traffic file, relative to the mission file");
  v("start", c.start, "recording time (UTC, e.g. 2024-05-01T10:00:00Z) at mission time 0; empty = the first report");
  v("max_interpolation_gap", c.max_interpolation_gap, "seconds between two reports still joined by a straight line", Limits::at_least(0));
  v("dead_reckon_limit", c.dead_reckon_limit, "seconds a ship is dead-reckoned past its last report before it is dropped", Limits::at_least(0));
  v("rate", c.rate, "node reports a second per ship", Limits{0, 50, true, false});
  v("group", c.group, "group of the contacts (for comms and collision ignore_groups)");
  v("type", c.type, "platform type of the contacts");
  v("prefix", c.prefix, "contact names are this prefix + the MMSI");
  v("default_length", c.default_length, "metres, for ships whose recording gives no size", Limits::above(0));
}

/// The mission's traffic: block, checked (unknown keys, ranges, the file's presence and its start
/// time); present == false without one. Throws mission::ConfigError naming the file, line and key.
TrafficConfig read_traffic_config(const mission::Mission& m);

/// The contacts' name prefix of the mission's traffic: block, "" without one. The block's keys are
/// checked (mission::ConfigError), its file is not looked for: a run directory's copy of the mission
/// has none beside it, and a viewer or replay only needs to know the recorded ships by name.
std::string recorded_prefix(const mission::Mission& m);

/// The replayed traffic of `m` in the mission's frame (the block's file, loaded); throws
/// mission::ConfigError naming the traffic file's problem at the block's `file` key.
ais::Traffic load_mission_traffic(const mission::Mission& m, const TrafficConfig& c, ais::DecodeStats& stats);

class AisApp : public app::App {
 public:
  AisApp(TrafficConfig config, ais::Traffic traffic, ais::DecodeStats stats);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "ais"; }
  void report(app::Report& out) const override;

 protected:
  void on_attach(app::Bus&) override {}

 private:
  struct Ship {
    std::string name;
    size_t cursor = 0;
    bool active = false;
    int32_t index = 0;
  };
  TrafficConfig config_;
  ais::Traffic traffic_;
  ais::DecodeStats stats_;
  ais::ReplayParams params_;
  double t0_ = 0;  // recording time at mission time 0
  std::vector<Ship> ships_;
  fhmsg::node_report_t msg_;
  size_t active_ = 0, dead_reckoned_ = 0, dropped_ = 0, appeared_ = 0;
  uint64_t published_ = 0;
  double now_ = 0;
};

}  // namespace forehand::shoreside
