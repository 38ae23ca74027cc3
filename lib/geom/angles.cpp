#include "geom/angles.hpp"

#include <cmath>

namespace forehand::geom {

double angle360(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r >= 360.0) r -= 360.0;  // fmod of a tiny negative number plus 360 can round to 360
  return r;
}

double angle180(double deg) {
  double r = angle360(deg);
  if (r > 180.0) r -= 360.0;
  return r;
}

double heading_diff(double a_deg, double b_deg) { return std::fabs(angle180(a_deg - b_deg)); }

Vec2 heading_vector(double heading_deg) {
  const double h = deg_to_rad(heading_deg);
  return {std::sin(h), std::cos(h)};
}

Vec2 velocity(double heading_deg, double speed) { return heading_vector(heading_deg) * speed; }

double bearing(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  if (d.x() == 0.0 && d.y() == 0.0) return 0.0;
  return angle360(rad_to_deg(std::atan2(d.x(), d.y())));
}

double relative_bearing(const Vec2& own, double own_heading_deg, const Vec2& target) {
  return angle360(bearing(own, target) - own_heading_deg);
}

double distance(const Vec2& a, const Vec2& b) { return (b - a).norm(); }

Vec2 closest_point_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  double s = (p - a).dot(ab) / len2;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return a + s * ab;
}

}  // namespace forehand::geom
