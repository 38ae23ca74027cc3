#include "tools/replay/replay_html.hpp"

#include <cmath>

#include "shoreside/viewer/page/fleet_page.hpp"
#include "shoreside/viewer/page/page_colours.hpp"
#include "tools/ais/density_svg.hpp"
#include "tools/ais/traffic_input.hpp"

namespace forehand::replay {

namespace {
double round_to(double v, double unit) { return std::round(v / unit) * unit; }
}  // namespace

std::string track_colour(size_t i) { return shoreside::track_colour(i); }
std::string encounter_colour(const std::string& event_class) { return shoreside::encounter_colour(event_class); }

nlohmann::json to_page_json(const ReplayData& d) {
  using nlohmann::json;
  json j;
  j["mission"] = d.mission;
  j["host"] = d.host;
  j["run_dir"] = d.run_dir;
  j["t_begin"] = round_to(d.t_begin, 0.01);
  j["t_end"] = round_to(d.t_end, 0.01);
  j["warnings"] = d.warnings;
  json vessels = json::array();
  for (size_t i = 0; i < d.tracks.size(); ++i) {
    const Track& tr = d.tracks[i];
    json t = json::array(), x = json::array(), y = json::array(), h = json::array(), v = json::array();
    for (const Pose& p : tr.poses) {
      t.push_back(round_to(p.t, 0.01));
      x.push_back(round_to(p.x, 0.01));
      y.push_back(round_to(p.y, 0.01));
      h.push_back(round_to(p.heading, 0.1));
      v.push_back(round_to(p.speed, 0.01));
    }
    vessels.push_back({{"name", tr.name}, {"group", tr.group}, {"source", tr.source}, {"colour", track_colour(i)},
                       {"samples_read", tr.samples_read}, {"t", t}, {"x", x}, {"y", y}, {"h", h}, {"v", v}});
  }
  j["vessels"] = vessels;
  json encounters = json::array();
  for (const Encounter& e : d.encounters) {
    encounters.push_back({{"t", round_to(e.t, 0.01)}, {"a", e.a}, {"b", e.b}, {"cpa", round_to(e.cpa_m, 0.01)},
                          {"class", e.event_class}, {"x", round_to(e.x, 0.01)}, {"y", round_to(e.y, 0.01)}});
  }
  j["encounters"] = encounters;
  json polygons = json::array();
  for (const Polygon& p : d.polygons) {
    json x = json::array(), y = json::array();
    for (const auto& [px, py] : p.points) {
      x.push_back(round_to(px, 0.01));
      y.push_back(round_to(py, 0.01));
    }
    polygons.push_back({{"label", p.label}, {"source", p.source}, {"x", x}, {"y", y}});
  }
  j["polygons"] = polygons;
  json classes = json::object();
  for (const char* c : {"encounter", "near_miss", "collision"}) classes[c] = encounter_colour(c);
  j["class_colours"] = classes;
  if (d.density) {
    // The cells as `forehand ais density -o grid.json` writes them, and the colour scale of its SVG.
    json layer = aistools::grid_json(d.density->grid);
    layer["source"] = d.density->source;
    layer["tracks"] = d.density->tracks;
    json palette = json::array();
    for (int k = 0; k <= 10; ++k) palette.push_back(aistools::density_colour(k / 10.0));
    layer["palette"] = palette;
    j["density"] = layer;
  }
  return j;
}

std::string render_html(const ReplayData& data) { return shoreside::fleet_page(to_page_json(data)); }

}  // namespace forehand::replay
