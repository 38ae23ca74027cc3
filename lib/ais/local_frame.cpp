#include "ais/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace forehand::ais {

LocalFrame::LocalFrame(LatLon origin) : origin_(origin) {
  if (!(std::fabs(origin.lat) <= 90) || !(std::fabs(origin.lon) <= 180)) {
    std::ostringstream os;
    os << "origin " << origin.lat << "," << origin.lon << " is not a latitude in [-90, 90] and a longitude in [-180, 180]";
    throw std::invalid_argument(os.str());
  }
  lc_ = std::make_unique<GeographicLib::LocalCartesian>(origin.lat, origin.lon, 0.0);
}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& o) : origin_(o.origin_), lc_(std::make_unique<GeographicLib::LocalCartesian>(*o.lc_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& o) {
  origin_ = o.origin_;
  lc_ = std::make_unique<GeographicLib::LocalCartesian>(*o.lc_);
  return *this;
}

void LocalFrame::forward(LatLon p, double& x, double& y) const {
  double z = 0;
  lc_->Forward(p.lat, p.lon, 0.0, x, y, z);
}

LatLon LocalFrame::reverse(double x, double y) const {
  // The tangent-plane point lies above the ellipsoid; solve for the ellipsoid point whose
  // projection is (x, y) by a few fixed-point steps (z follows the earth's curvature).
  LatLon p{};
  double h = 0, z = 0;
  for (int i = 0; i < 4; ++i) {
    lc_->Reverse(x, y, z, p.lat, p.lon, h);
    double xx = 0, yy = 0;
    lc_->Forward(p.lat, p.lon, 0.0, xx, yy, z);
  }
  lc_->Reverse(x, y, z, p.lat, p.lon, h);
  return p;
}

LatLon parse_lat_lon(const std::string& text) {
  std::istringstream is(text);
  LatLon p;
  char comma = 0;
  if (!(is >> p.lat >> comma >> p.lon) || comma != ',' || !(is >> std::ws).eof()) {
    throw std::invalid_argument("'" + text + "' is not LAT,LON in degrees (e.g. 55.68,12.60)");
  }
  if (!(std::fabs(p.lat) <= 90) || !(std::fabs(p.lon) <= 180)) {
    throw std::invalid_argument("'" + text + "': latitude must be within [-90, 90] and longitude within [-180, 180]");
  }
  return p;
}

}  // namespace forehand::ais
