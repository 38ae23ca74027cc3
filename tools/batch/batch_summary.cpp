#include "tools/batch/batch_summary.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "stats/descriptive.hpp"
#include "stats/two_sample.hpp"
#include "tools/batch/run_row.hpp"

namespace forehand::tools {

namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string num(const nlohmann::json& v, const char* f = "%.2f") {
  if (v.is_null()) return "-";
  const double d = v.get<double>();
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, d);
  return buf;
}

std::string pval(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  const double p = v.get<double>();
  if (p < 0.0001) return "<0.0001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

std::string ci(const nlohmann::json& g) {
  if (g["ci95_lo"].is_null()) return "-";
  return "[" + num(g["ci95_lo"]) + ", " + num(g["ci95_hi"]) + "]";
}

std::string change(const nlohmann::json& g) {
  if (g["change_pct"].is_null()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f%%", g["change_pct"].get<double>());
  return buf;
}

std::vector<std::vector<std::string>> table_cells(const nlohmann::json& s) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : s["metrics"]) {
    bool first = true;
    for (const auto& g : m["groups"]) {
      rows.push_back({first ? m["label"].get<std::string>() : "", g["group"].get<std::string>(), std::to_string(g["n"].get<int>()),
                      num(g["mean"]), num(g["sd"]), change(g), ci(g), pval(g["welch_p"]), pval(g["mann_whitney_p"])});
      first = false;
    }
  }
  return rows;
}

const std::vector<std::string> kHeader = {"metric", "group", "n", "mean", "sd", "vs control", "95% CI of difference",
                                          "Welch p", "Mann-Whitney p"};

}  // namespace

std::vector<double> metric_values(const std::vector<nlohmann::json>& rows, const std::string& group, const std::string& metric) {
  std::vector<double> out;
  for (const auto& r : rows) {
    if (r.at("group") != group) continue;
    const auto& ms = r.at("metrics");
    const auto v = ms.find(metric);
    if (v != ms.end() && !v->is_null()) out.push_back(v->get<double>());
  }
  return out;
}

nlohmann::json summarize_batch(const std::vector<nlohmann::json>& rows, const Experiment& e) {
  nlohmann::json s;
  s["experiment"] = e.name;
  s["control"] = e.control;
  s["metrics"] = nlohmann::json::array();
  for (const auto& metric : batch_metrics()) {
    nlohmann::json m{{"metric", metric.key}, {"label", metric.label}, {"groups", nlohmann::json::array()}};
    const auto control = metric_values(rows, e.control, metric.key);
    const auto control_mean = stats::mean(control);
    for (const auto& group : e.groups) {
      const auto x = metric_values(rows, group.name, metric.key);
      nlohmann::json g{{"group", group.name}, {"n", x.size()}, {"mean", opt(stats::mean(x))}, {"sd", opt(stats::sample_sd(x))},
                       {"change_pct", nullptr}, {"diff", nullptr}, {"ci95_lo", nullptr}, {"ci95_hi", nullptr},
                       {"welch_t", nullptr}, {"welch_df", nullptr}, {"welch_p", nullptr}, {"mann_whitney_u", nullptr},
                       {"mann_whitney_p", nullptr}};
      if (group.name != e.control) {
        if (control_mean && stats::mean(x)) g["change_pct"] = opt(stats::percent_change(*control_mean, *stats::mean(x)));
        if (const auto w = stats::welch_t_test(control, x)) {
          g["diff"] = w->diff;
          g["ci95_lo"] = w->ci_lo;
          g["ci95_hi"] = w->ci_hi;
          g["welch_t"] = std::isinf(w->t) ? nlohmann::json(nullptr) : nlohmann::json(w->t);
          g["welch_df"] = w->df;
          g["welch_p"] = w->p;
        }
        if (const auto u = stats::mann_whitney_u(control, x)) {
          g["mann_whitney_u"] = u->u_a;
          g["mann_whitney_p"] = u->p;
        }
      }
      m["groups"].push_back(g);
    }
    s["metrics"].push_back(m);
  }
  return s;
}

std::string summary_table(const nlohmann::json& s) {
  auto rows = table_cells(s);
  std::vector<size_t> w(kHeader.size());
  for (size_t c = 0; c < kHeader.size(); ++c) w[c] = kHeader[c].size();
  for (const auto& r : rows)
    for (size_t c = 0; c < r.size(); ++c) w[c] = std::max(w[c], r[c].size());
  std::ostringstream os;
  auto line = [&](const std::vector<std::string>& r) {
    for (size_t c = 0; c < r.size(); ++c) {
      const bool left = c < 2;
      const std::string pad(w[c] - r[c].size(), ' ');
      os << (c ? "  " : "") << (left ? r[c] + pad : pad + r[c]);
    }
    os << "\n";
  };
  line(kHeader);
  for (const auto& r : rows) line(r);
  return os.str();
}

std::string summary_markdown(const nlohmann::json& s, const std::string& header) {
  std::ostringstream os;
  os << header << "\n\n";
  os << "Against the control group `" << s["control"].get<std::string>()
     << "`: % change of the mean, 95% confidence interval of the difference of means (Welch), Welch's t-test "
        "and Mann-Whitney U (normal approximation, tie-corrected, continuity-corrected) two-sided p-values. "
        "Runs where a metric is undefined (e.g. the mean CPA of no collisions) are left out of that metric.\n\n";
  os << "|";
  for (const auto& h : kHeader) os << " " << h << " |";
  os << "\n|";
  for (size_t c = 0; c < kHeader.size(); ++c) os << (c < 2 ? "---|" : "---:|");
  os << "\n";
  for (const auto& r : table_cells(s)) {
    os << "|";
    for (const auto& c : r) os << " " << c << " |";
    os << "\n";
  }
  return os.str();
}

}  // namespace forehand::tools
