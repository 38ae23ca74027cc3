#pragma once
// The traffic lane of the planned phase: a convex polygon, and where the straight line from
// ownship to its goal first meets it (MOOS XYPolygon::dist_to_poly along a bearing).

#include <optional>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::density {

class ConvexPolygon {
 public:
  /// Throws std::invalid_argument saying what is wrong: fewer than 3 vertices, a vertex not
  /// finite, two consecutive vertices equal, all vertices on one line, or not convex (a reflex
  /// corner or an edge crossing another). Either winding order is accepted.
  explicit ConvexPolygon(std::vector<geom::Vec2> vertices);

  /// The vertices as given.
  const std::vector<geom::Vec2>& vertices() const { return given_; }
  /// Inside or on the boundary.
  bool contains(const geom::Vec2& p) const;
  /// Distance from p to the polygon: 0 inside or on the boundary.
  double distance_outside(const geom::Vec2& p) const;
  /// Distance along the ray from `p` in unit direction `dir` to the polygon's boundary where the
  /// ray enters it; 0 when p is inside; nullopt when the ray misses the polygon.
  std::optional<double> ray_distance(const geom::Vec2& p, const geom::Vec2& dir) const;

 private:
  std::vector<geom::Vec2> given_;
  std::vector<geom::Vec2> ccw_;  // counter-clockwise in x east / y north
};

}  // namespace forehand::density
