#include "tools/batch/run_row.hpp"

#include <cstdio>
#include <sstream>

#include "tools/colregs/colregs_analysis.hpp"
#include "tools/text/format.hpp"

namespace forehand::tools {

const std::vector<Metric>& batch_metrics() {
  static const std::vector<Metric> m = {
      {"encounters", "encounters", "encounters"},
      {"encounter_cpa_mean_m", "mean encounter CPA (m)"},
      {"near_misses", "near misses", "near_misses"},
      {"near_miss_cpa_mean_m", "mean near-miss CPA (m)"},
      {"collisions", "collisions", "collisions"},
      {"collision_cpa_mean_m", "mean collision CPA (m)"},
      {"collision_worst_m", "worst collision CPA (m)"},
      {"ownship_transits", "ownship transits"},
      {"ownship_mean_speed_mps", "ownship mean speed (m/s)"},
      {"time_per_crossing_s", "time per crossing (s)"},
      // After the first ten so that existing columns keep their places.
      {"colregs_encounters", "COLREGS encounters (ownship)"},
      {"colregs_starboard_first_rate", "COLREGS starboard-first rate"},
      {"colregs_stand_on_kept_rate", "COLREGS stand-on kept rate"},
      {"colregs_mean_protocol", "COLREGS mean protocol score"},
      {"colregs_mean_score", "COLREGS mean score"},
      // Counted as MOOS's uFldCollisionDetect would (sampled ranges): comparable with MOOS results.
      {"moos_encounters", "encounters (MOOS counting)", "moos_encounters"},
      {"moos_encounter_cpa_mean_m", "mean encounter CPA (MOOS counting, m)"},
      {"moos_near_misses", "near misses (MOOS counting)", "moos_near_misses"},
      {"moos_collisions", "collisions (MOOS counting)", "moos_collisions"},
      // Exposure, and every count per unit of it.
      {"lane_transits", "ownship lane transits"},
      {"distance_km", "ownship distance (km)"},
      {"lane_time_h", "ownship time in the lane (h)"},
      {"encounters_per_transit", "encounters per lane transit", "encounters", "lane_transits"},
      {"encounters_per_km", "encounters per km", "encounters", "distance_km"},
      {"encounters_per_lane_h", "encounters per lane-hour", "encounters", "lane_time_h"},
      {"near_misses_per_transit", "near misses per lane transit", "near_misses", "lane_transits"},
      {"near_misses_per_km", "near misses per km", "near_misses", "distance_km"},
      {"near_misses_per_lane_h", "near misses per lane-hour", "near_misses", "lane_time_h"},
      {"collisions_per_transit", "collisions per lane transit", "collisions", "lane_transits"},
      {"collisions_per_km", "collisions per km", "collisions", "distance_km"},
      {"collisions_per_lane_h", "collisions per lane-hour", "collisions", "lane_time_h"},
      {"moos_encounters_per_transit", "encounters per lane transit (MOOS counting)", "moos_encounters", "lane_transits"},
      {"moos_encounters_per_km", "encounters per km (MOOS counting)", "moos_encounters", "distance_km"},
      {"moos_encounters_per_lane_h", "encounters per lane-hour (MOOS counting)", "moos_encounters", "lane_time_h"},
      {"moos_near_misses_per_transit", "near misses per lane transit (MOOS counting)", "moos_near_misses", "lane_transits"},
      {"moos_near_misses_per_km", "near misses per km (MOOS counting)", "moos_near_misses", "distance_km"},
      {"moos_near_misses_per_lane_h", "near misses per lane-hour (MOOS counting)", "moos_near_misses", "lane_time_h"},
      {"moos_collisions_per_transit", "collisions per lane transit (MOOS counting)", "moos_collisions", "lane_transits"},
      {"moos_collisions_per_km", "collisions per km (MOOS counting)", "moos_collisions", "distance_km"},
      {"moos_collisions_per_lane_h", "collisions per lane-hour (MOOS counting)", "moos_collisions", "lane_time_h"},
  };
  return m;
}

namespace {
nlohmann::json mean_or_null(double sum, int n) { return n ? nlohmann::json(sum / n) : nlohmann::json(nullptr); }

// The ownship's events of one counting, as alogcd counts them: a collision is also a near miss.
struct OwnshipCounts {
  int enc = 0, near = 0, coll = 0;
  double enc_sum = 0, near_sum = 0, coll_sum = 0;
  nlohmann::json worst = nullptr;
  nlohmann::json cpas = nlohmann::json::array();
};

OwnshipCounts count_ownship(const nlohmann::json& events, const std::string& ownship) {
  OwnshipCounts c;
  for (const auto& ev : events) {
    if (ev.at("a") != ownship && ev.at("b") != ownship) continue;  // contact-contact pairs do not count
    const double cpa = ev.at("cpa_m").get<double>();
    const std::string cls = ev.at("class").get<std::string>();
    ++c.enc;
    c.enc_sum += cpa;
    c.cpas.push_back(cpa);
    if (cls != "encounter") {
      ++c.near;
      c.near_sum += cpa;
    }
    if (cls == "collision") {
      ++c.coll;
      c.coll_sum += cpa;
      if (c.worst.is_null() || cpa < c.worst.get<double>()) c.worst = cpa;
    }
  }
  return c;
}

// count / exposure, null when either is null or the exposure is 0.
nlohmann::json per(const nlohmann::json& count, const nlohmann::json& exposure) {
  if (!count.is_number() || !exposure.is_number() || exposure.get<double>() <= 0) return nullptr;
  return count.get<double>() / exposure.get<double>();
}
}  // namespace

nlohmann::json make_row(const PlannedRun& run, const nlohmann::json& s, const std::string& ownship) {
  nlohmann::json row;
  row["group"] = run.group;
  row["index"] = run.index;
  row["seed"] = run.seed;
  nlohmann::json draws = nlohmann::json::object();
  for (const auto& d : run.draws) {
    double v = 0;
    try {
      v = d.value.as<double>();
      draws[d.name] = v;
    } catch (const YAML::Exception&) {
      draws[d.name] = d.text;
    }
  }
  row["draws"] = draws;
  const OwnshipCounts c = count_ownship(s.at("encounters").at("events"), ownship);
  const auto& own = s.at("vessels").at(ownship);
  nlohmann::json m;
  m["encounters"] = c.enc;
  m["encounter_cpa_mean_m"] = mean_or_null(c.enc_sum, c.enc);
  m["near_misses"] = c.near;
  m["near_miss_cpa_mean_m"] = mean_or_null(c.near_sum, c.near);
  m["collisions"] = c.coll;
  m["collision_cpa_mean_m"] = mean_or_null(c.coll_sum, c.coll);
  m["collision_worst_m"] = c.worst;
  m["ownship_transits"] = own.at("waypoints_captured");
  m["ownship_mean_speed_mps"] = own.at("mean_speed_mps");
  m["time_per_crossing_s"] = own.value("mean_leg_time_s", nlohmann::json(nullptr));
  if (s.contains("encounters_moos")) {
    const OwnshipCounts mc = count_ownship(s.at("encounters_moos").at("events"), ownship);
    m["moos_encounters"] = mc.enc;
    m["moos_encounter_cpa_mean_m"] = mean_or_null(mc.enc_sum, mc.enc);
    m["moos_near_misses"] = mc.near;
    m["moos_collisions"] = mc.coll;
  }
  m["distance_km"] = own.at("distance_m").get<double>() / 1000;
  if (own.contains("lane")) {
    m["lane_transits"] = own.at("lane").at("transits");
    m["lane_time_h"] = own.at("lane").at("time_s").get<double>() / 3600;
  }
  for (const auto& metric : batch_metrics()) {
    if (metric.exposure) m[metric.key] = per(m.value(metric.count, nlohmann::json(nullptr)), m.value(metric.exposure, nlohmann::json(nullptr)));
  }
  row["metrics"] = m;
  row["duration_s"] = s.at("duration_s");
  row["encounter_cpas_m"] = c.cpas;
  return row;
}

namespace {
void put_colregs_metrics(nlohmann::json& row, const colregs::Analysis& a) {
  auto& m = row["metrics"];
  const auto& t = a.totals;
  const bool ok = a.errors.empty();
  const auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  m["colregs_encounters"] = ok ? nlohmann::json(t.encounters) : nlohmann::json(nullptr);
  m["colregs_starboard_first_rate"] = ok ? opt(t.starboard_first_rate) : nullptr;
  m["colregs_stand_on_kept_rate"] =
      ok && t.stand_on_required ? nlohmann::json(static_cast<double>(t.stand_on_kept) / t.stand_on_required) : nullptr;
  m["colregs_mean_protocol"] = ok && t.encounters ? nlohmann::json(t.mean_protocol) : nullptr;
  m["colregs_mean_score"] = ok && t.encounters ? nlohmann::json(t.mean_score) : nullptr;
}
}  // namespace

void add_colregs_metrics(nlohmann::json& row, const std::filesystem::path& run_dir, const std::string& ownship) {
  put_colregs_metrics(row, colregs::analyse({run_dir.string()}, {ownship, {}}));
}

void add_colregs_metrics(nlohmann::json& row, const std::filesystem::path& run_dir, const std::string& ownship,
                         const mission::Mission& m, std::map<std::string, std::vector<geom::TrackPoint>> nav_tracks) {
  colregs::RunTracks tracks;
  for (auto& [name, track] : nav_tracks) {
    if (track.empty()) return add_colregs_metrics(row, run_dir, ownship);
    geom::sort_unique_by_time(track);  // as read_run_tracks does
    tracks.source[name] = "NAV";
    tracks.tracks[name] = std::move(track);
  }
  if (tracks.tracks.empty()) return add_colregs_metrics(row, run_dir, ownship);
  tracks.mission = m;
  put_colregs_metrics(row, colregs::analyse_tracks(run_dir.string(), std::move(tracks), {ownship, {}}));
}

namespace {
std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return text::csv_field(v.get<std::string>());  // a chosen value may hold a comma
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
  return buf;
}
}  // namespace

std::string rows_csv(const std::vector<nlohmann::json>& rows, const Experiment& e) {
  std::ostringstream os;
  os << "group,index,seed";
  for (const auto& d : e.draws) os << "," << d.name;
  for (const auto& m : batch_metrics()) os << "," << m.key;
  os << "\n";
  for (const auto& r : rows) {
    os << r["group"].get<std::string>() << "," << r["index"].get<int>() << "," << r["seed"].get<int>();
    for (const auto& d : e.draws) os << "," << cell(r.at("draws").value(d.name, nlohmann::json(nullptr)));
    for (const auto& m : batch_metrics()) os << "," << cell(r.at("metrics").value(m.key, nlohmann::json(nullptr)));
    os << "\n";
  }
  return os.str();
}

}  // namespace forehand::tools
