#include "tools/batch/power_plan.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "stats/descriptive.hpp"
#include "stats/power.hpp"
#include "tools/batch/batch_summary.hpp"
#include "tools/batch/run_row.hpp"

namespace forehand::tools {

namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json opt(const std::optional<int>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

int planned_runs(const Experiment& e, const std::string& group) {
  for (const auto& g : e.groups)
    if (g.name == group) return g.runs;
  return 0;
}

std::string cell(const nlohmann::json& v, const char* f = "%.3g") {
  if (v.is_null()) return "-";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}

std::string pct(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * v.get<double>());
  return buf;
}

}  // namespace

nlohmann::json plan_from_pilot(const std::vector<nlohmann::json>& rows, const Experiment& e, const PlanTarget& target) {
  nlohmann::json out{{"source", "pilot"}, {"power", target.power}, {"alpha", target.alpha}, {"metrics", nlohmann::json::array()}};
  for (const auto& metric : batch_metrics()) {
    const auto control = metric_values(rows, e.control, metric.key);
    for (const auto& group : e.groups) {
      if (group.name == e.control) continue;
      const auto x = metric_values(rows, group.name, metric.key);
      const auto mc = stats::mean(control), mx = stats::mean(x);
      const auto sc = stats::sample_sd(control), sx = stats::sample_sd(x);
      nlohmann::json r{{"metric", metric.key}, {"label", metric.label}, {"group", group.name}, {"diff", nullptr},
                       {"sd_control", opt(sc)}, {"sd_group", opt(sx)}, {"n_control", control.size()}, {"n_group", x.size()},
                       {"pilot_power", nullptr}, {"runs_needed", nullptr}, {"planned_runs", planned_runs(e, group.name)},
                       {"planned_power", nullptr}};
      if (mc && mx && sc && sx) {
        const double diff = *mx - *mc;
        r["diff"] = diff;
        r["pilot_power"] = opt(stats::welch_power(diff, *sc, *sx, static_cast<int>(control.size()), static_cast<int>(x.size()), target.alpha));
        r["runs_needed"] = opt(stats::runs_per_group(diff, *sc, *sx, target.power, target.alpha));
        r["planned_power"] = opt(stats::welch_power(diff, *sc, *sx, planned_runs(e, e.control), planned_runs(e, group.name), target.alpha));
      }
      out["metrics"].push_back(r);
    }
  }
  return out;
}

nlohmann::json plan_from_effect(double effect, double sd, const Experiment& e, const PlanTarget& target) {
  nlohmann::json out{{"source", "stated"}, {"power", target.power}, {"alpha", target.alpha}, {"metrics", nlohmann::json::array()}};
  for (const auto& group : e.groups) {
    if (group.name == e.control) continue;
    out["metrics"].push_back({{"metric", "stated"}, {"label", "stated effect"}, {"group", group.name}, {"diff", effect},
                              {"sd_control", sd}, {"sd_group", sd}, {"n_control", nullptr}, {"n_group", nullptr},
                              {"pilot_power", nullptr}, {"runs_needed", opt(stats::runs_per_group(effect, sd, sd, target.power, target.alpha))},
                              {"planned_runs", group.runs},
                              {"planned_power", opt(stats::welch_power(effect, sd, sd, planned_runs(e, e.control), group.runs, target.alpha))}});
  }
  return out;
}

std::string plan_table(const nlohmann::json& plan) {
  const std::vector<std::string> header = {"metric", "group", "difference", "sd control", "sd group", "pilot runs",
                                           "pilot power", "runs needed", "planned runs", "planned power"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : plan["metrics"]) {
    const std::string pilot_runs = r["n_control"].is_null() ? "-" : cell(r["n_control"]) + " + " + cell(r["n_group"]);
    rows.push_back({r["label"].get<std::string>(), r["group"].get<std::string>(), cell(r["diff"]), cell(r["sd_control"]),
                    cell(r["sd_group"]), pilot_runs, pct(r["pilot_power"]), cell(r["runs_needed"]), cell(r["planned_runs"]),
                    pct(r["planned_power"])});
  }
  std::vector<size_t> w(header.size());
  for (size_t c = 0; c < header.size(); ++c) w[c] = header[c].size();
  for (const auto& r : rows)
    for (size_t c = 0; c < r.size(); ++c) w[c] = std::max(w[c], r[c].size());
  std::ostringstream os;
  char head[160];
  std::snprintf(head, sizeof head, "Runs per group for %.0f%% power at alpha %.2g (two-sided Welch t-test), %s:\n",
                100 * plan["power"].get<double>(), plan["alpha"].get<double>(),
                plan["source"] == "pilot" ? "differences and sds of the pilot batch" : "the stated effect and sd");
  os << head;
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t c = 0; c < r.size(); ++c) {
      const std::string pad(w[c] - r[c].size(), ' ');
      os << (c ? "  " : "") << (c < 2 ? r[c] + pad : pad + r[c]);
    }
    os << "\n";
  };
  line(header);
  for (const auto& r : rows) line(r);
  os << "runs needed '-': no difference in the pilot, or more than 10^6 runs.\n";
  return os.str();
}

std::vector<nlohmann::json> load_rows(const std::string& batch_dir) {
  const std::filesystem::path p = std::filesystem::path(batch_dir) / "runs.json";
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read (a pilot is a finished batch's --out folder)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& ex) {
    throw std::runtime_error(p.string() + ": not JSON: " + ex.what());
  }
  if (!j.is_array()) throw std::runtime_error(p.string() + ": expected a list of run rows");
  std::vector<nlohmann::json> rows;
  for (const auto& r : j) {
    if (!r.is_object() || !r.contains("group") || !r.contains("metrics")) {
      throw std::runtime_error(p.string() + ": a row without \"group\" and \"metrics\"");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace forehand::tools
