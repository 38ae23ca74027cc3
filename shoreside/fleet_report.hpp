#pragma once

#include <fhmsg/node_report_t.hpp>

#include "fleet/report.hpp"

namespace forehand::shoreside {

/// The transport-free report the shoreside math works on, from a node report on the bus.
inline fleet::Report to_fleet_report(const fhmsg::node_report_t& r) {
  fleet::Report out;
  out.name = r.name;
  out.group = r.group;
  out.t = static_cast<double>(r.utime) * 1e-6;
  out.x = r.x;
  out.y = r.y;
  out.heading = r.heading;
  out.speed = r.speed;
  return out;
}

}  // namespace forehand::shoreside
