#include "density/lane_exposure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <string>

namespace forehand::density {

LaneExposure::LaneExposure(ConvexPolygon lane, double rejoin_s) : lane_(std::move(lane)), rejoin_s_(rejoin_s) {
  if (!(std::isfinite(rejoin_s) && rejoin_s >= 0)) {
    throw std::invalid_argument("LaneExposure.rejoin_s must be >= 0 s, got " + std::to_string(rejoin_s));
  }
  // The width of a convex polygon: over its edges, the least of the greatest distance of a vertex
  // from the edge's line.
  const auto& v = lane_.vertices();
  double width = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) {
    const geom::Vec2 a = v[i], d = (v[(i + 1) % v.size()] - a).normalized();
    double far = 0;
    for (const auto& p : v) far = std::max(far, std::fabs(d.x() * (p - a).y() - d.y() * (p - a).x()));
    width = std::min(width, far);
  }
  half_width_ = width / 2;
}

bool LaneExposure::went_through() const { return visits_ > 0 && !inside_ && (exit_ - entry_).norm() >= half_width_; }

int LaneExposure::transits() const { return transits_ + (went_through() ? 1 : 0); }

void LaneExposure::add(double t, const geom::Vec2& p) {
  if (have_ && !(t > last_t_)) return;
  const bool inside = lane_.contains(p);
  if (have_) {
    const double dt = t - last_t_, ds = (p - last_p_).norm();
    const double share = (inside ? 0.5 : 0.0) + (inside_ ? 0.5 : 0.0);
    distance_ += ds;
    time_inside_ += share * dt;
    distance_inside_ += share * ds;
    if (inside_ && !inside) {
      last_exit_t_ = t;
      exit_ = p;
    }
  }
  if (inside && (!have_ || !inside_) && (visits_ == 0 || t - last_exit_t_ > rejoin_s_)) {
    if (went_through()) ++transits_;  // the visit before this one is over
    ++visits_;
    entry_ = p;
  }
  have_ = true;
  inside_ = inside;
  last_t_ = t;
  last_p_ = p;
}

}  // namespace forehand::density
