#include "tools/batch/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "stats/descriptive.hpp"
#include "tools/text/svg.hpp"

namespace forehand::tools {

namespace {

std::string f(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

}  // namespace

std::string box_strip_svg(const std::string& title, const std::string& y_label, const std::vector<PlotGroup>& groups) {
  const double W = 640, H = 420, left = 70, right = 20, top = 40, bottom = 60;
  double lo = 0, hi = 1;
  bool any = false;
  for (const auto& g : groups)
    for (double v : g.values) {
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
  if (!any || hi - lo < 1e-9) {  // no spread to show: a unit range around the value
    const double c = any ? lo : 0.5;
    lo = c - 1;
    hi = c + 1;
  }
  const double step = text::nice_step(hi - lo, 6);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  auto y = [&](double v) { return top + (H - top - bottom) * (1 - (v - lo) / (hi - lo)); };
  const double band = (W - left - right) / static_cast<double>(std::max<size_t>(1, groups.size()));

  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
     << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << text::xml_escape(title) << "</text>\n";
  for (double t = lo; t <= hi + step / 2; t += step) {
    os << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << f(y(t)) << "\" y2=\"" << f(y(t))
       << "\" stroke=\"#e4e4e4\"/>\n";
    char lab[32];
    std::snprintf(lab, sizeof lab, "%g", std::fabs(t) < step * 1e-9 ? 0.0 : t);
    os << "<text x=\"" << left - 6 << "\" y=\"" << f(y(t) + 4) << "\" text-anchor=\"end\">" << lab << "</text>\n";
  }
  os << "<line x1=\"" << left << "\" x2=\"" << left << "\" y1=\"" << top << "\" y2=\"" << H - bottom << "\" stroke=\"#444\"/>\n";
  os << "<text transform=\"translate(16," << (top + H - bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << text::xml_escape(y_label)
     << "</text>\n";
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const auto& g = groups[gi];
    const char* colour = text::kSeriesColours[gi % std::size(text::kSeriesColours)];
    const double cx = left + band * (static_cast<double>(gi) + 0.5);
    const double bw = std::min(60.0, band * 0.3);
    std::vector<double> v = g.values;
    std::sort(v.begin(), v.end());
    const auto m = stats::mean(v);
    os << "<text x=\"" << f(cx) << "\" y=\"" << H - bottom + 20 << "\" text-anchor=\"middle\">" << text::xml_escape(g.name) << "</text>\n";
    os << "<text x=\"" << f(cx) << "\" y=\"" << H - bottom + 36 << "\" text-anchor=\"middle\" fill=\"#666\">n = " << v.size();
    if (m) os << ", mean " << f(*m);
    os << "</text>\n";
    if (v.empty()) continue;
    const double q1 = *stats::quantile_sorted(v, 0.25), med = *stats::quantile_sorted(v, 0.5), q3 = *stats::quantile_sorted(v, 0.75);
    const double bx = cx - bw - 4;  // box left of centre, dots right of it
    os << "<line x1=\"" << f(bx + bw / 2) << "\" x2=\"" << f(bx + bw / 2) << "\" y1=\"" << f(y(v.front())) << "\" y2=\""
       << f(y(v.back())) << "\" stroke=\"" << colour << "\"/>\n";
    for (double w : {v.front(), v.back()})
      os << "<line x1=\"" << f(bx + bw / 4) << "\" x2=\"" << f(bx + 3 * bw / 4) << "\" y1=\"" << f(y(w)) << "\" y2=\"" << f(y(w))
         << "\" stroke=\"" << colour << "\"/>\n";
    os << "<rect x=\"" << f(bx) << "\" y=\"" << f(y(q3)) << "\" width=\"" << f(bw) << "\" height=\"" << f(std::max(1.0, y(q1) - y(q3)))
       << "\" fill=\"" << colour << "\" fill-opacity=\"0.25\" stroke=\"" << colour << "\"/>\n";
    os << "<line x1=\"" << f(bx) << "\" x2=\"" << f(bx + bw) << "\" y1=\"" << f(y(med)) << "\" y2=\"" << f(y(med))
       << "\" stroke=\"" << colour << "\" stroke-width=\"2.5\"/>\n";
    for (size_t i = 0; i < g.values.size(); ++i) {
      const double jitter = std::fmod(static_cast<double>(i) * 0.6180339887, 1.0);  // golden-ratio spread
      os << "<circle cx=\"" << f(cx + 4 + jitter * bw) << "\" cy=\"" << f(y(g.values[i])) << "\" r=\"2.5\" fill=\"" << colour
         << "\" fill-opacity=\"0.6\"/>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace forehand::tools
