#include "tools/batch/run_row.hpp"

#include <cstdio>
#include <sstream>

#include "tools/colregs/colregs_analysis.hpp"
#include "tools/text/format.hpp"

namespace forehand::tools {

const std::vector<Metric>& batch_metrics() {
  static const std::vector<Metric> m = {
      {"encounters", "encounters"},
      {"encounter_cpa_mean_m", "mean encounter CPA (m)"},
      {"near_misses", "near misses"},
      {"near_miss_cpa_mean_m", "mean near-miss CPA (m)"},
      {"collisions", "collisions"},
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
  };
  return m;
}

namespace {
nlohmann::json mean_or_null(double sum, int n) { return n ? nlohmann::json(sum / n) : nlohmann::json(nullptr); }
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
  int enc = 0, near = 0, coll = 0;
  double enc_sum = 0, near_sum = 0, coll_sum = 0;
  nlohmann::json worst = nullptr;
  nlohmann::json cpas = nlohmann::json::array();
  for (const auto& ev : s.at("encounters").at("events")) {
    if (ev.at("a") != ownship && ev.at("b") != ownship) continue;  // contact-contact pairs do not count
    const double cpa = ev.at("cpa_m").get<double>();
    const std::string cls = ev.at("class").get<std::string>();
    ++enc;
    enc_sum += cpa;
    cpas.push_back(cpa);
    if (cls != "encounter") {  // a collision is also a near miss, as alogcd counts them
      ++near;
      near_sum += cpa;
    }
    if (cls == "collision") {
      ++coll;
      coll_sum += cpa;
      if (worst.is_null() || cpa < worst.get<double>()) worst = cpa;
    }
  }
  const auto& own = s.at("vessels").at(ownship);
  nlohmann::json m;
  m["encounters"] = enc;
  m["encounter_cpa_mean_m"] = mean_or_null(enc_sum, enc);
  m["near_misses"] = near;
  m["near_miss_cpa_mean_m"] = mean_or_null(near_sum, near);
  m["collisions"] = coll;
  m["collision_cpa_mean_m"] = mean_or_null(coll_sum, coll);
  m["collision_worst_m"] = worst;
  m["ownship_transits"] = own.at("waypoints_captured");
  m["ownship_mean_speed_mps"] = own.at("mean_speed_mps");
  m["time_per_crossing_s"] = own.value("mean_leg_time_s", nlohmann::json(nullptr));
  row["metrics"] = m;
  row["duration_s"] = s.at("duration_s");
  row["encounter_cpas_m"] = cpas;
  return row;
}

void add_colregs_metrics(nlohmann::json& row, const std::filesystem::path& run_dir, const std::string& ownship) {
  const auto a = colregs::analyse({run_dir.string()}, {ownship, {}});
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
