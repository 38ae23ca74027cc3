#include "cpa/cpa.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "util/clones.hpp"

namespace forehand::cpa {

namespace {

// Below this a rate of closure is rounding noise (a perpendicular course computed through sin/cos).
constexpr double kRocZero = 1e-9;
// Offsets (m) and closing speeds (m/s) below these are sin/cos rounding noise: a vessel on a line
// or moving parallel to it, where the noise would otherwise predict a crossing years away.
constexpr double kOnLine = 1e-9;
constexpr double kNoMotion = 1e-9;

void check_horizon(double horizon) {
  if (std::isnan(horizon) || horizon < 0) {
    std::ostringstream msg;
    msg << "cpa: horizon must be >= 0 s (got " << horizon << ")";
    throw std::invalid_argument(msg.str());
  }
}

double non_negative(double speed) { return speed > 0 ? speed : 0.0; }

}  // namespace

CourseTable::CourseTable(const ivp::Axis& course) : ux_(course.n), uy_(course.n) {
  for (int i = 0; i < course.n; ++i) {
    const geom::Vec2 u = geom::heading_vector(course.value(i));
    ux_(i) = u.x();
    uy_(i) = u.y();
  }
}

CpaEngine::CpaEngine(const geom::Vec2& own_pos, const Track& contact)
    : own_pos_(own_pos),
      contact_(contact),
      rel_(own_pos - contact.pos),
      cn_vel_(geom::velocity(contact.heading, non_negative(contact.speed))),
      cn_fwd_(geom::heading_vector(contact.heading)),
      cn_stbd_(geom::heading_vector(contact.heading + 90)),
      range_(rel_.norm()),
      along_(rel_.dot(cn_fwd_)),
      lateral_(rel_.dot(cn_stbd_)),
      cn_speed_(non_negative(contact.speed)) {}

Approach CpaEngine::approach(double course, double speed, double horizon) const {
  return approach(geom::heading_vector(course), speed, horizon);
}

Approach CpaEngine::approach(const geom::Vec2& unit, double speed, double horizon) const {
  check_horizon(horizon);
  const geom::Vec2 w = non_negative(speed) * unit - cn_vel_;
  const double k2 = w.dot(w);
  const double k1 = 2.0 * rel_.dot(w);
  if (!(k2 > 0)) return {range_, 0.0};  // identical velocities: the range never changes
  double t = -k1 / (2.0 * k2);
  if (t <= 0) return {range_, 0.0};
  t = std::min(t, horizon);
  const double d2 = t * (k2 * t + k1) + rel_.dot(rel_);
  return {d2 > 0 ? std::sqrt(d2) : 0.0, t};
}

double CpaEngine::range_at(double course, double speed, double t) const {
  const geom::Vec2 w = geom::velocity(course, non_negative(speed)) - cn_vel_;
  return (rel_ + t * w).norm();
}

double CpaEngine::rate_of_closure(double course, double speed) const {
  return rate_of_closure(geom::heading_vector(course), speed);
}

double CpaEngine::rate_of_closure(const geom::Vec2& unit, double speed) const {
  const geom::Vec2 w = non_negative(speed) * unit - cn_vel_;
  if (range_ == 0) return -w.norm();
  const double roc = -rel_.dot(w) / range_;
  return std::fabs(roc) < kRocZero ? 0.0 : roc;
}

double CpaEngine::bearing_rate(double course, double speed) const {
  return bearing_rate(geom::heading_vector(course), speed);
}

double CpaEngine::bearing_rate(const geom::Vec2& unit, double speed) const {
  if (range_ == 0) return 0.0;
  const geom::Vec2 w = non_negative(speed) * unit - cn_vel_;
  // bearing = atan2(rx, ry) with r = contact - own = -rel_ and dr/dt = -w.
  const double rad_per_s = (rel_.y() * w.x() - rel_.x() * w.y()) / (range_ * range_);
  return geom::rad_to_deg(rad_per_s);
}

LineCrossing CpaEngine::line_crossing(double course, double speed) const {
  return line_crossing(geom::heading_vector(course), speed);
}

LineCrossing CpaEngine::line_crossing(const geom::Vec2& unit, double speed) const {
  const double s = non_negative(speed);
  const double along = along_;
  const double lateral = lateral_;
  // The contact moves along its own line, so only ownship's motion closes the lateral offset.
  const double w_lat = s * unit.dot(cn_stbd_);
  const double w_along = s * unit.dot(cn_fwd_) - cn_speed_;
  if (std::fabs(lateral) < kOnLine) return {true, 0.0, along};
  if (std::fabs(w_lat) < kNoMotion || !(lateral * w_lat < 0)) return {};
  const double t = -lateral / w_lat;
  return {true, t, along + w_along * t};
}

BeamPassing CpaEngine::beam_passing(double course, double speed) const {
  return beam_passing(geom::heading_vector(course), speed);
}

BeamPassing CpaEngine::beam_passing(const geom::Vec2& unit, double speed) const {
  const double s = non_negative(speed);
  const double along = along_;
  const double lateral = lateral_;
  const double w_lat = s * unit.dot(cn_stbd_);
  const double w_along = s * unit.dot(cn_fwd_) - cn_speed_;
  if (std::fabs(w_along) < kNoMotion || along * w_along > 0) return {};
  const double t = std::fabs(along) < kOnLine ? 0.0 : -along / w_along;
  return {true, t, lateral + w_lat * t};
}

// Built for AVX2 and for any x86-64, picked at load time (same bits: no FMA, every operation rounds
// as written): AvdColregs builds a few of these grids per helm iteration.
FOREHAND_AVX2_CLONES
ivp::Grid CpaEngine::cpa_grid(const CourseTable& courses, const ivp::Axis& speed, double horizon) const {
  check_horizon(horizon);
  const int nc = courses.size();
  const double* ux = courses.ux().data();
  const double* uy = courses.uy().data();
  const double vx = cn_vel_.x(), vy = cn_vel_.y(), rx = rel_.x(), ry = rel_.y();
  const double k0 = rel_.dot(rel_);
  ivp::Grid out(nc, speed.n);
  // One pass per speed column, no temporaries: AvdColregs builds a few of these grids per helm
  // iteration. |rel + w t|^2 = k2 t^2 + k1 t + k0 with relative velocity w = s u(course) - v.
  for (int j = 0; j < speed.n; ++j) {
    const double s = non_negative(speed.value(j));
    double* col = &out(0, j);
    for (int i = 0; i < nc; ++i) {
      const double wx = ux[i] * s - vx;
      const double wy = uy[i] * s - vy;
      const double k2 = wx * wx + wy * wy;
      const double k1 = 2.0 * (rx * wx + ry * wy);
      // Cells with k2 == 0 or t* <= 0 take t = 0, which evaluates to the current range. Every
      // branch is a select of values computed unconditionally, so the loop vectorises.
      const double t_star = -k1 / (2.0 * k2);
      double t = k2 > 0 ? t_star : 0.0;
      t = std::min(std::max(t, 0.0), horizon);
      const double d2 = t * (k2 * t + k1) + k0;
      // sqrt in the same pass (correctly rounded, as Eigen's packet sqrt was in a second pass over
      // the grid): this file is built with -fno-math-errno, so it vectorises.
      col[i] = std::sqrt(d2 > 0 ? d2 : 0.0);
    }
  }
  return out;
}

ivp::Grid CpaEngine::cpa_grid(const ivp::Domain& d, double horizon) const {
  return cpa_grid(CourseTable(d.course), d.speed, horizon);
}

Approach current_approach(const Track& own, const Track& contact, double horizon) {
  return CpaEngine(own.pos, contact).approach(own.heading, own.speed, horizon);
}

double speed_in_heading(double heading, double speed, double along_heading) {
  return speed * geom::heading_vector(heading).dot(geom::heading_vector(along_heading));
}

}  // namespace forehand::cpa
