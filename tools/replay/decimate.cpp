#include "tools/replay/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace forehand::replay {

namespace {

// Where linear interpolation in time between a and b puts the vessel at time t.
double off_by(const Pose& a, const Pose& b, const Pose& p) {
  const double span = b.t - a.t;
  const double f = span > 0 ? (p.t - a.t) / span : 0.0;
  return std::hypot(p.x - (a.x + f * (b.x - a.x)), p.y - (a.y + f * (b.y - a.y)));
}

// A run of poses between two kept ones, and its worst pose.
struct Segment {
  size_t a, b;
  size_t worst;
  double error;
  bool operator<(const Segment& o) const { return error < o.error; }
};

Segment measure(const std::vector<Pose>& p, size_t a, size_t b) {
  Segment s{a, b, a, -1};
  for (size_t i = a + 1; i < b; ++i) {
    const double e = off_by(p[a], p[b], p[i]);
    if (e > s.error) {
      s.error = e;
      s.worst = i;
    }
  }
  return s;
}

}  // namespace

std::vector<Pose> decimate(const std::vector<Pose>& poses, size_t max_points, double tolerance_m) {
  if (max_points < 2) throw std::invalid_argument("max_points must be at least 2");
  if (poses.size() <= 2) return poses;
  std::vector<bool> keep(poses.size(), false);
  keep.front() = keep.back() = true;
  size_t kept = 2;
  std::priority_queue<Segment> worst_first;
  worst_first.push(measure(poses, 0, poses.size() - 1));
  while (kept < max_points && !worst_first.empty()) {
    const Segment s = worst_first.top();
    worst_first.pop();
    if (s.error <= tolerance_m) break;  // the worst left is good enough, so is every other
    keep[s.worst] = true;
    ++kept;
    if (s.worst - s.a > 1) worst_first.push(measure(poses, s.a, s.worst));
    if (s.b - s.worst > 1) worst_first.push(measure(poses, s.worst, s.b));
  }
  std::vector<Pose> out;
  out.reserve(kept);
  for (size_t i = 0; i < poses.size(); ++i)
    if (keep[i]) out.push_back(poses[i]);
  return out;
}

double interpolation_error(const std::vector<Pose>& original, const std::vector<Pose>& kept) {
  double worst = 0;
  if (kept.empty()) return original.empty() ? 0 : INFINITY;
  size_t j = 0;
  for (const Pose& p : original) {
    while (j + 1 < kept.size() && kept[j + 1].t <= p.t) ++j;
    const Pose& a = kept[j];
    const Pose& b = j + 1 < kept.size() ? kept[j + 1] : kept[j];
    worst = std::max(worst, p.t <= a.t ? std::hypot(p.x - a.x, p.y - a.y) : off_by(a, b, p));
  }
  return worst;
}

}  // namespace forehand::replay
