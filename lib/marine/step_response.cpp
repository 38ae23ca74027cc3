#include "marine/step_response.hpp"

#include <algorithm>
#include <cmath>

namespace forehand::marine {

std::optional<double> first_crossing(const std::vector<Sample>& s, double from, double level, bool rising) {
  auto reached = [&](double v) { return rising ? v >= level : v <= level; };
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i].t < from || !reached(s[i].v)) continue;
    if (i == 0 || s[i - 1].t < from || s[i].v == s[i - 1].v) return s[i].t;
    const double f = (level - s[i - 1].v) / (s[i].v - s[i - 1].v);  // in (0, 1]: the previous one had not reached it
    return s[i - 1].t + f * (s[i].t - s[i - 1].t);
  }
  return std::nullopt;
}

double overshoot(const std::vector<Sample>& s, double from, double target, bool rising) {
  double worst = 0;
  for (const auto& p : s)
    if (p.t >= from) worst = std::max(worst, rising ? p.v - target : target - p.v);
  return worst;
}

std::optional<double> mean_rate(const std::vector<Sample>& s, double from, double a, double b) {
  const bool rising = b > a;
  const auto ta = first_crossing(s, from, a, rising);
  if (!ta) return std::nullopt;
  const auto tb = first_crossing(s, *ta, b, rising);
  if (!tb || *tb <= *ta) return std::nullopt;
  return (b - a) / (*tb - *ta);
}

double path_length(const std::vector<std::pair<double, double>>& xy) {
  double d = 0;
  for (size_t i = 1; i < xy.size(); ++i) d += std::hypot(xy[i].first - xy[i - 1].first, xy[i].second - xy[i - 1].second);
  return d;
}

}  // namespace forehand::marine
