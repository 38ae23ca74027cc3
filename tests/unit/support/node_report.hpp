#pragma once
// Test helper: a node report of `name` at mission time t (s) and position (x, y), moving at
// `speed`; the other fields are left for the test to set.
#include <fhmsg/node_report_t.hpp>

#include <string>

#include "clock/clock.hpp"

namespace forehand::test_support {

inline fhmsg::node_report_t node_report(const std::string& name, double t, double x, double y, double speed = 0) {
  fhmsg::node_report_t r{};
  r.utime = clock::to_utime(t);
  r.name = name;
  r.x = x;
  r.y = y;
  r.speed = speed;
  return r;
}

}  // namespace forehand::test_support
