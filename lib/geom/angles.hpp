#pragma once
// Compass-heading geometry (MOOS conventions): 0 = north (+y), 90 = east (+x), degrees.

#include <Eigen/Core>

namespace forehand::geom {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to [0, 360).
double angle360(double deg);
/// Wraps an angle to (-180, 180].
double angle180(double deg);
/// Smallest absolute difference between two headings, in [0, 180].
double heading_diff(double a_deg, double b_deg);

/// Unit vector of a compass heading: (sin h, cos h).
Vec2 heading_vector(double heading_deg);
/// Velocity vector of a compass heading and speed (m/s).
Vec2 velocity(double heading_deg, double speed);

/// Compass bearing from a to b in [0, 360); 0 when a == b (MOOS relAng).
double bearing(const Vec2& a, const Vec2& b);
/// Bearing of `target` relative to the bow of a vessel at `own` heading `own_heading`, [0, 360).
double relative_bearing(const Vec2& own, double own_heading_deg, const Vec2& target);

double distance(const Vec2& a, const Vec2& b);

/// Foot of the perpendicular from p onto segment a-b, clamped to the segment.
Vec2 closest_point_on_segment(const Vec2& a, const Vec2& b, const Vec2& p);

}  // namespace forehand::geom
