#pragma once
// Geodetic (WGS 84 latitude, longitude) <-> local x east / y north metres about an origin, like
// MOOS's LatOrigin / LongOrigin. GeographicLib's LocalCartesian: an exact rotation of
// earth-centred coordinates onto the tangent plane at the origin (points on the ellipsoid, height 0).

#include <memory>
#include <string>

namespace GeographicLib {
class LocalCartesian;
}

namespace forehand::ais {

struct LatLon {
  double lat = 0, lon = 0;  // degrees
};

class LocalFrame {
 public:
  /// Throws std::invalid_argument unless |lat| <= 90 and |lon| <= 180.
  explicit LocalFrame(LatLon origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);

  LatLon origin() const { return origin_; }
  /// Metres east (x) and north (y) of the origin on the tangent plane.
  void forward(LatLon p, double& x, double& y) const;
  /// The point on the ellipsoid whose tangent-plane position is (x, y).
  LatLon reverse(double x, double y) const;

 private:
  LatLon origin_;
  std::unique_ptr<GeographicLib::LocalCartesian> lc_;
};

/// Parses "LAT,LON" (degrees); throws std::invalid_argument naming the text.
LatLon parse_lat_lon(const std::string& text);

}  // namespace forehand::ais
