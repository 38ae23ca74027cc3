#include "waypoint/waypoint_engine.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace forehand::waypoint {

namespace {

[[noreturn]] void reject(const std::string& field, const std::string& rule, double got) {
  std::ostringstream msg;
  msg << "WaypointParams." << field << " " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

// The angle at the waypoint between the leg's start and ownship is >= 90 degrees exactly when the
// dot product is <= 0. A zero-length side has no angle; MOOS's three-point angle returns 0 there,
// so it does not count as a crossing.
bool crossed_line(const geom::Vec2& start, const geom::Vec2& wpt, const geom::Vec2& ownship) {
  const geom::Vec2 back = start - wpt;
  const geom::Vec2 own = ownship - wpt;
  if (back.squaredNorm() == 0.0 || own.squaredNorm() == 0.0) return false;
  return back.dot(own) <= 0.0;
}

}  // namespace

void validate(const WaypointParams& p) {
  if (p.points.empty()) throw std::invalid_argument("WaypointParams.points must not be empty");
  for (const auto& pt : p.points) {
    if (!pt.allFinite()) throw std::invalid_argument("WaypointParams.points must be finite");
  }
  if (!(p.speed >= 0) || !std::isfinite(p.speed)) reject("speed", "must be finite and >= 0", p.speed);
  if (!(p.capture_radius > 0) || !std::isfinite(p.capture_radius)) {
    reject("capture_radius", "must be finite and > 0", p.capture_radius);
  }
  if (!(p.slip_radius >= 0) || !std::isfinite(p.slip_radius)) {
    reject("slip_radius", "must be finite and >= 0", p.slip_radius);
  }
  if (p.repeat < 0) reject("repeat", "must be >= 0", p.repeat);
  if (!std::isfinite(p.lead)) reject("lead", "must be finite (<= 0 turns it off)", p.lead);
  if (p.lead_damper != -1 && (!(p.lead_damper > 0) || !std::isfinite(p.lead_damper))) {
    reject("lead_damper", "must be -1 (off) or finite and > 0", p.lead_damper);
  }
}

WaypointEngine::WaypointEngine(WaypointParams p) : params_(std::move(p)) { validate(params_); }

void WaypointEngine::keep_progress_of(const WaypointEngine& old) {
  if (!(old.params_.points == params_.points)) return;
  index_ = old.index_;
  cycles_ = old.cycles_;
  repeats_so_far_ = old.repeats_so_far_;
  captures_ = old.captures_;
  slips_ = old.slips_;
  line_crossings_ = old.line_crossings_;
  min_dist_ = old.min_dist_;
  previous_point_ = old.previous_point_;
  last_arrival_ = old.last_arrival_;
}

geom::Vec2 WaypointEngine::next_point() const { return params_.points[static_cast<std::size_t>(index_)]; }

double WaypointEngine::distance_to_next(const geom::Vec2& ownship) const {
  return geom::distance(ownship, next_point());
}

Arrival WaypointEngine::arrival_at(const geom::Vec2& ownship, double dist) const {
  if (dist < params_.capture_radius) return Arrival::captured;
  // min_dist_ already includes this iteration, so dist > min_dist_ means "now moving away".
  if (params_.slip_radius > params_.capture_radius && dist > min_dist_ &&
      min_dist_ <= params_.slip_radius) {
    return Arrival::slipped;
  }
  if (params_.capture_line && previous_point_ && crossed_line(*previous_point_, next_point(), ownship)) {
    return Arrival::crossed_line;
  }
  return Arrival::none;
}

Progress WaypointEngine::update(const geom::Vec2& ownship) {
  if (!previous_point_) previous_point_ = ownship;

  const double dist = distance_to_next(ownship);
  if (min_dist_ < 0 || dist < min_dist_) min_dist_ = dist;

  last_arrival_ = arrival_at(ownship, dist);
  switch (last_arrival_) {
    case Arrival::none:
      return Progress::running;
    case Arrival::captured:
      ++captures_;
      break;
    case Arrival::slipped:
      ++slips_;
      break;
    case Arrival::crossed_line:
      ++line_crossings_;
      break;
  }

  previous_point_ = next_point();
  // The closest approach belongs to the point just reached; the next point starts afresh, so a
  // slip cannot fire on the very next iteration from a stale minimum.
  min_dist_ = -1;
  ++index_;
  if (index_ < static_cast<int>(params_.points.size())) return Progress::advanced;

  index_ = 0;
  ++cycles_;
  const bool perpetual = params_.forever || params_.repeat > 0;
  bool completed = !perpetual;
  if (perpetual) {
    ++repeats_so_far_;
    completed = !params_.forever && repeats_so_far_ > params_.repeat;
  }
  if (!completed) return Progress::cycled;
  reset_for_new_traversal();
  return Progress::completed;
}

void WaypointEngine::reset_for_new_traversal() {
  // Cycle and hit counts describe the route's history and survive, as in MOOS; only the
  // traversal state restarts.
  repeats_so_far_ = 0;
  index_ = 0;
  min_dist_ = -1;
}

geom::Vec2 WaypointEngine::track_point(const geom::Vec2& ownship) const {
  const geom::Vec2 next = next_point();
  if (!(params_.lead > 0)) return next;

  geom::Vec2 anchor;
  if (index_ > 0) {
    anchor = params_.points[static_cast<std::size_t>(index_ - 1)];
  } else if (cycles_ > 0) {
    anchor = params_.points.back();
  } else {
    return next;
  }

  const geom::Vec2 leg = next - anchor;
  const double leg_len = leg.norm();
  if (leg_len == 0.0) return next;  // a repeated point has no track line to follow

  const geom::Vec2 foot = geom::closest_point_on_segment(anchor, next, ownship);
  double factor = 1.0;
  if (params_.lead_damper > 0) {
    const double off_track = geom::distance(ownship, foot);
    // Near the line the vehicle can afford to look further ahead, which damps weaving.
    if (off_track < params_.lead_damper) factor = 1.0 + 2.0 * (1.0 - off_track / params_.lead_damper);
  }
  const double step = std::min(geom::distance(foot, next), params_.lead * factor);
  return foot + leg * (step / leg_len);
}

}  // namespace forehand::waypoint
