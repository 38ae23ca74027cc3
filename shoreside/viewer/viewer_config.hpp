#pragma once
// shoreside.viewer: the live viewer's settings. The block's presence is what makes `forehand
// launch` start forehand-viewer; every key has a default, so `viewer: {}` is enough.

#include <string>

#include "mission/fields.hpp"
#include "mission/mission.hpp"

namespace forehand::shoreside {

struct ViewerConfig {
  std::string bind = "127.0.0.1";  // loopback only unless the mission says otherwise
  int port = 8480;                 // the first port tried; the next free one up to port + 19 is taken
  double frame_rate = 10;          // deltas per wall second, at most 10 (the page redraws on each)
  double trail = 600;              // mission seconds of trail a new page gets and keeps
  int trail_points = 2000;         // per vessel, newest kept
  double trail_spacing = 1;        // mission seconds between kept trail points
  double stale = 5;                // a vessel silent this long (mission s) is drawn grey
  int max_queue = 64;              // frames waiting for one client; beyond it the oldest are dropped
  int max_clients = 16;
  bool pulses = true;              // comms-range pulses on each vessel's reports
};

template <class V>
void visit(V& v, ViewerConfig& c) {
  using mission::Limits;
  v("bind", c.bind, "address to serve on (127.0.0.1 = this machine only; 0.0.0.0 = every interface)");
  v("port", c.port, "TCP port to serve on (taken: the next free one up to port + 19; 0 = any free port)", Limits::between(0, 65535));
  v("frame_rate", c.frame_rate, "updates sent per wall second", Limits{0, 10, true, false});
  v("trail", c.trail, "mission seconds of trail kept per vessel", Limits::at_least(0));
  v("trail_points", c.trail_points, "most trail points kept per vessel", Limits::between(2, 1000000));
  v("trail_spacing", c.trail_spacing, "mission seconds between kept trail points", Limits::at_least(0));
  v("stale", c.stale, "a vessel silent this many mission seconds is drawn grey", Limits::above(0));
  v("max_queue", c.max_queue, "frames queued per client before the oldest are dropped", Limits::between(2, 100000));
  v("max_clients", c.max_clients, "pages connected at once", Limits::between(1, 1000));
  v("pulses", c.pulses, "draw a comms-range pulse on each vessel's reports");
}

/// shoreside.viewer of `m`, checked (mission::ConfigError naming the key); nullopt-like: `present`
/// is false when the mission has no viewer block.
struct ViewerSettings {
  bool present = false;
  ViewerConfig config;
};
ViewerSettings viewer_settings(const mission::Mission& m);

}  // namespace forehand::shoreside
