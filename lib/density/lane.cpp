#include "density/lane.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace forehand::density {

namespace {
double cross(const geom::Vec2& a, const geom::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<geom::Vec2> vertices) : given_(std::move(vertices)) {
  const size_t n = given_.size();
  if (n < 3) throw std::invalid_argument("polygon needs at least 3 vertices, got " + std::to_string(n));
  for (const auto& v : given_)
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) throw std::invalid_argument("polygon vertex is not finite");
  double scale = 0;
  for (size_t i = 0; i < n; ++i) {
    const double len = (given_[(i + 1) % n] - given_[i]).norm();
    if (len == 0) throw std::invalid_argument("polygon has two consecutive equal vertices (vertex " + std::to_string(i) + ")");
    scale = std::max(scale, len);
  }
  // Convex: every corner turns the same way, and the turns add up to one full turn (a star
  // polygon turns the same way at every corner but twice around).
  const double eps = 1e-9 * scale * scale;
  int sign = 0;
  double turning = 0;
  for (size_t i = 0; i < n; ++i) {
    const geom::Vec2 e0 = given_[(i + 1) % n] - given_[i];
    const geom::Vec2 e1 = given_[(i + 2) % n] - given_[(i + 1) % n];
    const double c = cross(e0, e1);
    turning += std::atan2(c, e0.dot(e1));
    if (std::fabs(c) <= eps) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) throw std::invalid_argument("polygon is not convex (reflex corner at vertex " + std::to_string((i + 1) % n) + ")");
    sign = s;
  }
  if (sign == 0) throw std::invalid_argument("polygon vertices all lie on one line");
  if (std::fabs(std::fabs(turning) - 2 * geom::kPi) > 1e-6) throw std::invalid_argument("polygon is not convex (its edges cross)");
  ccw_ = given_;
  if (sign < 0) std::reverse(ccw_.begin(), ccw_.end());
}

bool ConvexPolygon::contains(const geom::Vec2& p) const {
  const size_t n = ccw_.size();
  for (size_t i = 0; i < n; ++i) {
    if (cross(ccw_[(i + 1) % n] - ccw_[i], p - ccw_[i]) < -1e-9) return false;
  }
  return true;
}

double ConvexPolygon::distance_outside(const geom::Vec2& p) const {
  if (contains(p)) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ccw_.size(); ++i) {
    best = std::min(best, geom::distance(p, geom::closest_point_on_segment(ccw_[i], ccw_[(i + 1) % ccw_.size()], p)));
  }
  return best;
}

std::optional<double> ConvexPolygon::ray_distance(const geom::Vec2& p, const geom::Vec2& dir) const {
  // Cyrus-Beck: the ray p + s dir (s >= 0) against every edge's inner half-plane.
  double s_in = 0, s_out = std::numeric_limits<double>::infinity();
  const size_t n = ccw_.size();
  for (size_t i = 0; i < n; ++i) {
    const geom::Vec2 e = ccw_[(i + 1) % n] - ccw_[i];
    const geom::Vec2 inward(-e.y(), e.x());  // left of a counter-clockwise edge
    const double num = inward.dot(p - ccw_[i]);  // >= 0 when p is on the inner side
    const double den = inward.dot(dir);
    if (den == 0) {
      if (num < 0) return std::nullopt;  // parallel to this edge and outside it
      continue;
    }
    const double s = -num / den;
    if (den > 0) {
      s_in = std::max(s_in, s);
    } else {
      s_out = std::min(s_out, s);
    }
    if (s_in > s_out) return std::nullopt;
  }
  return s_in;
}

}  // namespace forehand::density
