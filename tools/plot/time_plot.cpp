#include "tools/plot/time_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tools/log/lcm_schema.hpp"
#include "tools/log/log_tools.hpp"
#include "tools/text/svg.hpp"
#include "vehicles/helm/shown_mode.hpp"

namespace forehand::plot {

namespace text = tools::text;

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

// The value at a dotted path of a decoded message, or nullptr.
const Json* at_path(const Json& message, const std::string& path) {
  const Json* at = &message;
  size_t from = 0;
  while (true) {
    const size_t dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

// The fields of a message a chart can draw (numbers and booleans), dotted.
std::set<std::string> numeric_fields(const Json& message) {
  std::set<std::string> out;
  const Json flat = logtools::flatten(message);
  for (auto it = flat.begin(); it != flat.end(); ++it)
    if (it.value().is_number() || it.value().is_boolean()) out.insert(it.key());
  return out;
}

// The .lcm member at a dotted path of a type, for its comment.
const logtools::LcmMember* member_at(const logtools::LcmStruct* s, const std::string& path) {
  const auto& schema = logtools::LcmSchema::project();
  size_t from = 0;
  while (s) {
    const size_t dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const logtools::LcmMember* m = nullptr;
    for (const auto& candidate : s->members)
      if (candidate.name == key) m = &candidate;
    if (!m || dot == std::string::npos) return m;
    s = schema.find(m->type);
    from = dot + 1;
  }
  return nullptr;
}

// What one vessel's log gave: channels seen, a decoded example of each, the mode changes.
struct LogPass {
  std::set<std::string> channels;
  std::map<std::string, Json> example;  // the first decodable message of each channel
  std::map<std::string, std::string> type;
  std::vector<std::pair<double, std::string>> modes;
};

std::string fmt(double v, int decimals = 1) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

SeriesSpec parse_series(const std::string& text) {
  const size_t colon = text.find(':');
  const size_t dot = colon == std::string::npos ? std::string::npos : text.find('.', colon + 1);
  if (colon == std::string::npos || colon == 0 || dot == std::string::npos || dot == colon + 1 || dot + 1 == text.size())
    throw std::invalid_argument("'" + text + "' is not a series; the form is VESSEL:CHANNEL.field, e.g. abe:NAV.heading");
  return {text.substr(0, colon), text.substr(colon + 1, dot - colon - 1), text.substr(dot + 1)};
}

std::string unit_of_comment(const std::string& comment) {
  std::string c;
  for (const char ch : comment) c += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  auto has = [&](const char* w) { return c.find(w) != std::string::npos; };
  if (has("microseconds")) return "us";
  if (has("metres per second") || has("m/s")) return "m/s";
  if (has("percent")) return "%";
  if (has("degrees")) return "deg";
  if (has("metres")) return "m";
  if (has("seconds")) return "s";
  return "";
}

std::vector<ModeSpan> mode_spans(const std::vector<std::pair<double, std::string>>& changes, double t0, double t1) {
  std::vector<ModeSpan> out;
  for (size_t i = 0; i < changes.size(); ++i) {
    const double from = std::max(t0, changes[i].first);
    const double to = std::min(t1, i + 1 < changes.size() ? changes[i + 1].first : t1);
    if (to > from) out.push_back({from, to, changes[i].second});
  }
  return out;
}

PlotData read_plot(const PlotRequest& r) {
  if (r.series.empty()) throw std::runtime_error("no series to plot; give VESSEL:CHANNEL.field, e.g. abe:NAV.heading");
  if (!(r.to > r.from)) throw std::runtime_error("--to " + fmt(r.to, 2) + " is not after --from " + fmt(r.from, 2));
  const fs::path logs = r.run_dir / "logs";
  std::error_code ec;
  if (!fs::is_directory(logs, ec)) throw std::runtime_error(r.run_dir.string() + ": not a run directory (no logs/ in it)");
  std::set<std::string> vessels;
  for (const auto& e : fs::directory_iterator(logs, ec))
    if (e.path().extension() == ".lcmlog") vessels.insert(e.path().stem().string());

  PlotData d;
  d.title = r.title.empty() ? r.run_dir.filename().string() : r.title;
  if (d.title.empty()) d.title = r.run_dir.parent_path().filename().string();  // "runs/x/"
  d.mode_vessel = r.mode_vessel.empty() ? r.series.front().vessel : r.mode_vessel == "none" ? "" : r.mode_vessel;
  std::vector<std::string> order;  // vessels to read, each once
  for (const auto& s : r.series) {
    d.series.push_back({s, "", "", {}, {}});
    if (std::find(order.begin(), order.end(), s.vessel) == order.end()) order.push_back(s.vessel);
  }
  if (!d.mode_vessel.empty() && std::find(order.begin(), order.end(), d.mode_vessel) == order.end()) order.push_back(d.mode_vessel);
  for (const auto& v : order)
    if (!vessels.count(v))
      throw std::runtime_error(r.run_dir.string() + ": no log of '" + v + "' (logs/" + v + ".lcmlog); logs in it: " + join(vessels));

  std::map<std::string, LogPass> passes;
  for (const auto& vessel : order) {
    LogPass& pass = passes[vessel];
    const bool shade = vessel == d.mode_vessel;
    const std::string warning = logtools::for_each_message(logs / (vessel + ".lcmlog"), [&](const logtools::LoggedMessage& m) {
      pass.channels.insert(m.channel);
      if (!m.fields) return;
      if (!pass.example.count(m.channel)) {
        pass.example[m.channel] = *m.fields;
        pass.type[m.channel] = m.type->name;
      }
      if (shade && m.channel == "HELM_STATE") {
        const Json* state = at_path(*m.fields, "state");
        const Json* mode = at_path(*m.fields, "mode");
        if (state && mode && state->is_string() && mode->is_string()) {
          const std::string shown = vehicles::shown_mode(state->get<std::string>(), mode->get<std::string>());
          if (pass.modes.empty() || pass.modes.back().second != shown) pass.modes.emplace_back(m.t, shown);
        }
      }
      if (m.t < r.from || m.t > r.to) return;
      for (auto& s : d.series) {
        if (s.spec.vessel != vessel || s.spec.channel != m.channel) continue;
        const Json* v = at_path(*m.fields, s.spec.field);
        if (!v || !(v->is_number() || v->is_boolean())) continue;  // reported below from the example
        s.t.push_back(m.t);
        s.v.push_back(v->is_boolean() ? (v->get<bool>() ? 1.0 : 0.0) : v->get<double>());
      }
    });
    if (!warning.empty()) d.warnings.push_back(warning);
  }

  bool any = false;
  double lo = r.to, hi = r.from;
  for (auto& s : d.series) {
    const LogPass& pass = passes[s.spec.vessel];
    const std::string log = (logs / (s.spec.vessel + ".lcmlog")).string();
    if (!pass.channels.count(s.spec.channel))
      throw std::runtime_error(s.spec.text() + ": no channel " + s.spec.channel + " in " + log + "; channels in it: " + join(pass.channels));
    const auto example = pass.example.find(s.spec.channel);
    if (example == pass.example.end())
      throw std::runtime_error(s.spec.text() + ": no message on " + s.spec.channel + " in " + log + " is of a known type");
    s.type = pass.type.at(s.spec.channel);
    const Json* v = at_path(example->second, s.spec.field);
    if (!v) throw std::runtime_error(s.spec.text() + ": " + s.type + " has no field " + s.spec.field + "; numeric fields: " + join(numeric_fields(example->second)));
    if (!(v->is_number() || v->is_boolean()))
      throw std::runtime_error(s.spec.text() + ": " + s.spec.field + " of " + s.type + " is not a number; numeric fields: " + join(numeric_fields(example->second)));
    const logtools::LcmMember* member = member_at(logtools::LcmSchema::project().find(s.type), s.spec.field);
    s.unit = member ? unit_of_comment(member->comment) : "";
    if (s.t.empty()) {
      d.warnings.push_back(s.spec.text() + ": no message in the window " + fmt(r.from, 2) + " - " + fmt(r.to, 2) + " s");
      continue;
    }
    any = true;
    lo = std::min(lo, s.t.front());
    hi = std::max(hi, s.t.back());
  }
  if (!any) throw std::runtime_error("no message of any series in the window " + fmt(r.from, 2) + " - " + fmt(r.to, 2) + " s");
  d.t0 = std::max(r.from, lo);
  d.t1 = std::min(r.to, hi);
  if (d.t1 <= d.t0) d.t1 = d.t0 + 1;
  if (!d.mode_vessel.empty()) {
    const auto& changes = passes[d.mode_vessel].modes;
    if (changes.empty()) d.warnings.push_back(d.mode_vessel + ": no HELM_STATE in its log; the helm mode is not shaded");
    d.modes = mode_spans(changes, d.t0, d.t1);
  }
  return d;
}

namespace {

struct Axis {
  std::string unit;
  double lo = 0, hi = 1, step = 1;
};

Axis axis_of(const std::string& unit, double lo, double hi) {
  if (hi - lo < 1e-9) {  // a constant: a unit range around it
    lo -= 1;
    hi += 1;
  }
  Axis a{unit, lo, hi, text::nice_step(hi - lo, 6)};
  if (unit == "deg" && hi - lo > 120) a.step = hi - lo > 240 ? 90 : 45;  // compass quarters
  a.lo = std::floor(lo / a.step) * a.step;
  a.hi = std::ceil(hi / a.step) * a.step;
  return a;
}

const char* const kModeFills[] = {"#dbe7f5", "#fde6cc", "#dcf0d5", "#f5d8d8", "#e6def2", "#efe6d6", "#e0e0e0"};

std::string tick_label(double v, double step) {
  if (std::fabs(v) < step * 1e-9) v = 0;
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

std::string plot_svg(const PlotData& d) {
  std::vector<std::string> units;
  for (const auto& s : d.series)
    if (std::find(units.begin(), units.end(), s.unit) == units.end()) units.push_back(s.unit);
  if (units.size() > 2) {
    std::string list;
    for (const auto& u : units) list += (list.empty() ? "" : ", ") + (u.empty() ? std::string("no unit") : u);
    throw std::invalid_argument("at most two units on one chart (one axis each side); these series have " + list + ": plot them apart");
  }
  std::vector<Axis> axes;
  for (const auto& u : units) {
    double lo = 0, hi = 0;
    bool any = false;
    for (const auto& s : d.series) {
      if (s.unit != u) continue;
      for (double v : s.v) {
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
      }
    }
    axes.push_back(axis_of(u, lo, hi));
  }
  std::vector<std::string> modes;  // distinct, in order of appearance
  for (const auto& m : d.modes)
    if (std::find(modes.begin(), modes.end(), m.mode) == modes.end()) modes.push_back(m.mode);

  const double W = 860, left = 70, right = axes.size() > 1 ? 70 : 25, top = 40, plot_h = 300;
  const double entry_w = 260, per_row = std::floor((W - left - right) / entry_w);
  const size_t entries = d.series.size() + modes.size();
  const double legend_rows = std::ceil(static_cast<double>(entries) / per_row);
  const double H = top + plot_h + 44 + legend_rows * 18 + 10;
  const double x0 = left, x1 = W - right, y0 = top, y1 = top + plot_h;
  auto X = [&](double t) { return x0 + (x1 - x0) * (t - d.t0) / (d.t1 - d.t0); };
  auto Y = [&](const Axis& a, double v) { return y1 - (y1 - y0) * (v - a.lo) / (a.hi - a.lo); };
  auto axis_index = [&](const std::string& unit) { return static_cast<size_t>(std::find(units.begin(), units.end(), unit) - units.begin()); };

  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
     << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << text::xml_escape(d.title) << "</text>\n";
  // Mode bands first, under everything else.
  for (const auto& m : d.modes) {
    const size_t k = static_cast<size_t>(std::find(modes.begin(), modes.end(), m.mode) - modes.begin());
    const double a = X(m.from), b = X(m.to);
    os << "<rect class=\"mode\" data-mode=\"" << text::xml_escape(m.mode) << "\" data-from=\"" << fmt(m.from, 2) << "\" data-to=\""
       << fmt(m.to, 2) << "\" x=\"" << fmt(a) << "\" y=\"" << y0 << "\" width=\"" << fmt(std::max(0.5, b - a)) << "\" height=\"" << plot_h
       << "\" fill=\"" << kModeFills[k % std::size(kModeFills)] << "\"><title>" << text::xml_escape(d.mode_vessel + ": " + m.mode) << " "
       << fmt(m.from, 2) << " - " << fmt(m.to, 2) << " s</title></rect>\n";
    if (b - a > 8 * static_cast<double>(m.mode.size()))
      os << "<text x=\"" << fmt(a + 4) << "\" y=\"" << y0 + 14 << "\" fill=\"#777\" font-size=\"11\">" << text::xml_escape(m.mode) << "</text>\n";
  }
  // Grid and ticks: time below, the first unit left, the second right.
  const double tstep = text::nice_step(d.t1 - d.t0, 8);
  for (double t = std::ceil(d.t0 / tstep) * tstep; t <= d.t1 + tstep * 1e-9; t += tstep) {
    os << "<line x1=\"" << fmt(X(t)) << "\" x2=\"" << fmt(X(t)) << "\" y1=\"" << y0 << "\" y2=\"" << y1 << "\" stroke=\"#000\" stroke-opacity=\"0.08\"/>\n";
    os << "<line x1=\"" << fmt(X(t)) << "\" x2=\"" << fmt(X(t)) << "\" y1=\"" << y1 << "\" y2=\"" << y1 + 5 << "\" stroke=\"#444\"/>\n";
    os << "<text class=\"xtick\" x=\"" << fmt(X(t)) << "\" y=\"" << y1 + 18 << "\" text-anchor=\"middle\">" << tick_label(t, tstep) << "</text>\n";
  }
  os << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y1 + 36 << "\" text-anchor=\"middle\">mission time (s)</text>\n";
  for (size_t ai = 0; ai < axes.size(); ++ai) {
    const Axis& a = axes[ai];
    const bool is_left = ai == 0;
    const double ax = is_left ? x0 : x1;
    for (double v = a.lo; v <= a.hi + a.step * 1e-9; v += a.step) {
      if (is_left)
        os << "<line x1=\"" << x0 << "\" x2=\"" << x1 << "\" y1=\"" << fmt(Y(a, v)) << "\" y2=\"" << fmt(Y(a, v)) << "\" stroke=\"#000\" stroke-opacity=\"0.08\"/>\n";
      os << "<line x1=\"" << ax << "\" x2=\"" << (is_left ? ax - 5 : ax + 5) << "\" y1=\"" << fmt(Y(a, v)) << "\" y2=\"" << fmt(Y(a, v)) << "\" stroke=\"#444\"/>\n";
      os << "<text class=\"ytick\" x=\"" << (is_left ? ax - 8 : ax + 8) << "\" y=\"" << fmt(Y(a, v) + 4) << "\" text-anchor=\"" << (is_left ? "end" : "start")
         << "\">" << tick_label(v, a.step) << "</text>\n";
    }
    std::string label;  // the fields on this axis, then the unit
    for (const auto& s : d.series)
      if (s.unit == a.unit && label.find(s.spec.field) == std::string::npos) label += (label.empty() ? "" : ", ") + s.spec.field;
    if (!a.unit.empty()) label += " (" + a.unit + ")";
    const double lx = is_left ? 16 : W - 12;
    os << "<text class=\"ylabel\" transform=\"translate(" << lx << "," << (y0 + y1) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
       << text::xml_escape(label) << "</text>\n";
    os << "<line x1=\"" << ax << "\" x2=\"" << ax << "\" y1=\"" << y0 << "\" y2=\"" << y1 << "\" stroke=\"#444\"/>\n";
  }
  os << "<line x1=\"" << x0 << "\" x2=\"" << x1 << "\" y1=\"" << y1 << "\" y2=\"" << y1 << "\" stroke=\"#444\"/>\n";
  // The series, one point per message.
  for (size_t si = 0; si < d.series.size(); ++si) {
    const Series& s = d.series[si];
    const Axis& a = axes[axis_index(s.unit)];
    os << "<path class=\"series\" data-series=\"" << text::xml_escape(s.spec.text()) << "\" fill=\"none\" stroke=\""
       << text::kSeriesColours[si % std::size(text::kSeriesColours)] << "\" stroke-width=\"1.5\" d=\"";
    for (size_t i = 0; i < s.t.size(); ++i) {
      // A compass heading wrapping past north starts a new stroke instead of a line across the chart.
      const bool wraps = i > 0 && s.unit == "deg" && std::fabs(s.v[i] - s.v[i - 1]) > 180;
      os << (i == 0 ? "M" : wraps ? " M" : " L") << fmt(X(s.t[i])) << "," << fmt(Y(a, s.v[i]));
    }
    os << "\"/>\n";
  }
  // Legend below the axis label: series, then modes.
  for (size_t e = 0; e < entries; ++e) {
    const double lx = x0 + entry_w * std::fmod(static_cast<double>(e), per_row);
    const double ly = y1 + 56 + 18 * std::floor(static_cast<double>(e) / per_row);
    if (e < d.series.size()) {
      const Series& s = d.series[e];
      os << "<line x1=\"" << lx << "\" x2=\"" << lx + 22 << "\" y1=\"" << ly - 4 << "\" y2=\"" << ly - 4 << "\" stroke=\""
         << text::kSeriesColours[e % std::size(text::kSeriesColours)] << "\" stroke-width=\"2.5\"/>\n";
      os << "<text class=\"legend\" x=\"" << lx + 28 << "\" y=\"" << ly << "\">" << text::xml_escape(s.spec.text())
         << (s.unit.empty() ? "" : " (" + s.unit + ")") << "</text>\n";
    } else {
      const size_t k = e - d.series.size();
      os << "<rect x=\"" << lx << "\" y=\"" << ly - 11 << "\" width=\"22\" height=\"12\" fill=\"" << kModeFills[k % std::size(kModeFills)]
         << "\" stroke=\"#bbb\"/>\n";
      os << "<text class=\"legend\" x=\"" << lx + 28 << "\" y=\"" << ly << "\">" << text::xml_escape(d.mode_vessel + " mode " + modes[k])
         << "</text>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace forehand::plot
