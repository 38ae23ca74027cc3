#pragma once
// What the live viewer knows about the fleet, built from the shoreside bus: each vessel's latest
// report and trail, the helm's shapes (VISUAL), encounter events, every app's appcast and the
// command acknowledgements. It writes two JSON frames for the page: a full snapshot (a page that
// just connected, or fell behind) and the delta since the last one. No sockets, no clock.

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <fhmsg/visual_t.hpp>
#include <nlohmann/json.hpp>

#include <deque>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "shoreside/viewer/viewer_config.hpp"

namespace forehand::shoreside {

/// The mission facts the page shows beside the live data.
struct PictureMission {
  std::string name, id;
  double comms_range = -1;  // metres, < 0 = unlimited (no pulses)
  struct Vessel {
    std::string name, type, group;
  };
  std::vector<Vessel> vessels;  // mission order: fixes each vessel's colour; the only vessels commands go to
  /// Recorded AIS ships (forehand-ais): names are this prefix + the MMSI ("" = the mission has no
  /// traffic: block), with the ships' names by MMSI where the recording gives one.
  std::string ais_prefix;
  std::map<std::string, std::string> ais_names;
};

class FleetPicture {
 public:
  FleetPicture(ViewerConfig config, PictureMission mission);

  /// A report of a vessel not in the mission adds it (colour after the mission's vessels).
  /// Reports with a non-finite pose are ignored and counted.
  void add_report(const fhmsg::node_report_t& r);
  void add_visual(const fhmsg::visual_t& v);
  void add_encounter(const fhmsg::encounter_t& e);
  void add_appcast(const fhmsg::appcast_t& a);
  void add_ack(const fhmsg::command_ack_t& a);
  /// A line from the viewer itself for every page (a command sent, or unanswered).
  void add_note(double t, const std::string& text, bool warning);

  /// Everything, for a page that has nothing yet; `now` is the mission time.
  nlohmann::json snapshot(double now) const;
  /// What changed since the last call (or since construction), then forgets it. Appcasts are
  /// included only when `with_appcasts` (they are the bulk of a frame; the viewer sends them
  /// about once a wall second). Returns null when nothing changed.
  nlohmann::json take_delta(double now, bool with_appcasts);

  size_t vessel_count() const { return vessels_.size(); }
  int64_t reports() const { return reports_; }
  int64_t rejected_reports() const { return rejected_; }
  bool knows_vessel(const std::string& name) const { return index_.count(name) > 0; }
  std::vector<std::string> vessel_names() const;
  /// The vessels a command can go to: the mission's own (they run a helm that acknowledges).
  std::vector<std::string> commandable_names() const;
  /// Why `name` takes no commands ("" when it does, or is unknown): e.g. "is a recorded AIS contact
  /// (MMSI 219000873, ASTRID): it takes no commands".
  std::string why_not_commandable(const std::string& name) const;

 private:
  struct Pose {
    double t, x, y, h, v;
  };
  struct Vessel {
    std::string name, type, group, colour, mode, allstop;
    double length = 0;
    bool heard = false;
    Pose latest{};
    std::deque<Pose> trail;
  };
  using VisualKey = std::tuple<std::string, std::string, std::string>;  // vessel, source, label

  Vessel& vessel(const std::string& name);
  void trim_trail(Vessel& v);
  nlohmann::json vessel_json(const Vessel& v, bool with_trail) const;
  nlohmann::json report_json(const Vessel& v) const;
  bool in_mission(const std::string& name) const;
  /// The MMSI of a recorded ship's name, or "".
  std::string ais_mmsi(const std::string& name) const;
  static nlohmann::json visual_json(const fhmsg::visual_t& v);
  static nlohmann::json encounter_json(const fhmsg::encounter_t& e);
  static nlohmann::json appcast_json(const fhmsg::appcast_t& a);
  static nlohmann::json ack_json(const fhmsg::command_ack_t& a);

  ViewerConfig config_;
  PictureMission mission_;
  std::vector<Vessel> vessels_;
  std::map<std::string, size_t> index_;
  std::map<VisualKey, fhmsg::visual_t> visuals_;
  std::deque<fhmsg::encounter_t> encounters_;
  std::map<std::pair<std::string, std::string>, fhmsg::appcast_t> appcasts_;  // node, app
  std::deque<nlohmann::json> acks_, notes_;
  fhmsg::encounter_t totals_{};
  double t_first_ = -1;
  int64_t reports_ = 0, rejected_ = 0;

  // Since the last delta.
  std::set<size_t> moved_;
  std::set<VisualKey> reshaped_;
  std::vector<fhmsg::encounter_t> new_encounters_;
  std::set<std::pair<std::string, std::string>> recast_;
  std::vector<nlohmann::json> new_acks_, new_notes_;
};

}  // namespace forehand::shoreside
