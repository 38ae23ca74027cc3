#include "tools/batch/batch_summary.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "stats/descriptive.hpp"
#include "stats/power.hpp"
#include "stats/rate_test.hpp"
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

std::string rate(const nlohmann::json& g) {
  if (g["rate_p"].is_null()) return "-";
  return (g["rate_ratio"].is_null() ? std::string("-") : num(g["rate_ratio"])) + " (" + pval(g["rate_p"]) + ")";
}

std::string power(const nlohmann::json& g) {
  if (g["power"].is_null()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * g["power"].get<double>());
  return buf;
}

std::string runs_needed(const nlohmann::json& g) {
  if (g["runs_for_80pct"].is_null()) return "-";
  return std::to_string(g["runs_for_80pct"].get<int>());
}

std::string flags(const nlohmann::json& g) {
  std::string out;
  for (const auto& f : g["flags"]) out += (out.empty() ? "" : "; ") + f.get<std::string>();
  return out.empty() ? "-" : out;
}

std::vector<std::vector<std::string>> table_cells(const nlohmann::json& s) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : s["metrics"]) {
    bool first = true;
    for (const auto& g : m["groups"]) {
      rows.push_back({first ? m["label"].get<std::string>() : "", g["group"].get<std::string>(), std::to_string(g["n"].get<int>()),
                      num(g["mean"]), num(g["sd"]), change(g), ci(g), pval(g["welch_p"]), pval(g["mann_whitney_p"]), rate(g),
                      power(g), runs_needed(g), flags(g)});
      first = false;
    }
  }
  return rows;
}

const std::vector<std::string> kHeader = {"metric", "group", "n", "mean", "sd", "vs control", "95% CI of difference",
                                          "Welch p", "Mann-Whitney p", "rate ratio (Poisson p)", "power", "runs for 80%", "flags"};

// Fewer events than this in a group (summed over its runs) and most runs are zeros: the normal
// approximations behind Welch's and Mann-Whitney's p are poor; the exact rate test still holds.
constexpr double kFewEvents = 5;
// Counts whose variance across runs exceeds this many times their mean are far from Poisson
// (the runs differ in their draws): the Poisson test's p is then too small.
constexpr double kOverDispersed = 2;

// Sum of the count and of its exposure (runs when none) over the runs of `group` where both are
// defined; the per-run counts for the dispersion.
struct Events {
  double count = 0, exposure = 0;
  std::vector<double> per_run;
};

Events events_of(const std::vector<nlohmann::json>& rows, const std::string& group, const Metric& metric) {
  Events e;
  for (const auto& r : rows) {
    if (r.at("group") != group) continue;
    const auto& ms = r.at("metrics");
    const auto k = ms.find(metric.count);
    if (k == ms.end() || !k->is_number()) continue;
    double exposure = 1;
    if (metric.exposure) {
      const auto x = ms.find(metric.exposure);
      if (x == ms.end() || !x->is_number()) continue;
      exposure = x->get<double>();
    }
    e.count += k->get<double>();
    e.exposure += exposure;
    e.per_run.push_back(k->get<double>());
  }
  return e;
}

// Rate test, dispersion and the few-events flag of a count metric, for one group against control.
void add_count_tests(nlohmann::json& g, const Events& control, const Events& x, bool is_control) {
  g["events"] = x.count;
  const auto d = stats::dispersion(x.per_run);
  g["dispersion"] = opt(d);
  if (x.count < kFewEvents) g["flags"].push_back("few events (" + num(nlohmann::json(x.count), "%.0f") + ")");
  if (d && *d > kOverDispersed) g["flags"].push_back("over-dispersed (var/mean " + num(nlohmann::json(*d), "%.1f") + ")");
  if (is_control) return;
  if (const auto t = stats::poisson_rate_test(control.count, control.exposure, x.count, x.exposure)) {
    g["rate_ratio"] = opt(t->ratio);
    g["rate_ratio_ci95_lo"] = t->ci_lo;
    g["rate_ratio_ci95_hi"] = std::isinf(t->ci_hi) ? nlohmann::json(nullptr) : nlohmann::json(t->ci_hi);
    g["rate_p"] = t->p;
  }
}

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
                       {"mann_whitney_p", nullptr}, {"rate_ratio", nullptr}, {"rate_p", nullptr}, {"power", nullptr},
                       {"runs_for_80pct", nullptr}, {"flags", nlohmann::json::array()}};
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
        // The Welch comparison's power at the difference observed (with the sds and runs observed),
        // and the runs per group that would give it 80 % at alpha 0.05.
        const auto sd_c = stats::sample_sd(control), sd_x = stats::sample_sd(x);
        if (sd_c && sd_x && !g["diff"].is_null()) {
          const double diff = g["diff"].get<double>();
          g["power"] = opt(stats::welch_power(diff, *sd_c, *sd_x, static_cast<int>(control.size()), static_cast<int>(x.size())));
          const auto n = stats::runs_per_group(diff, *sd_c, *sd_x);
          g["runs_for_80pct"] = n ? nlohmann::json(*n) : nlohmann::json(nullptr);
        }
      }
      if (metric.count) {
        add_count_tests(g, events_of(rows, e.control, metric), events_of(rows, group.name, metric), group.name == e.control);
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
        "Runs where a metric is undefined (e.g. the mean CPA of no collisions) are left out of that metric. "
        "For counts, the rate ratio and the exact conditional Poisson test of the two groups' events over their "
        "exposure (runs, lane transits, km or lane-hours); power is the Welch comparison's at the difference "
        "observed (alpha 0.05), and runs for 80% the runs per group that would reach 80 % power at that difference. "
        "Flags: few events (fewer than 5 in the group: trust the rate test over Welch and Mann-Whitney), "
        "over-dispersed (variance across runs above twice the mean: the Poisson p is too small; trust Welch and "
        "Mann-Whitney).\n\n";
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
