#include "colregs/contact_state.hpp"

#include <algorithm>
#include <cmath>

namespace forehand::colregs {

namespace {
constexpr double kHistorySpan = 5;    // s kept
constexpr double kMinRateSpan = 4;    // s needed for a rate
}  // namespace

ContactState contact_state(const cpa::Track& os, const cpa::Track& cn) {
  ContactState s;
  s.os = os;
  s.cn = cn;
  const cpa::CpaEngine fwd(os.pos, cn);   // ownship candidates against the contact
  const cpa::CpaEngine rev(cn.pos, os);   // the contact's own track against ownship
  s.range = fwd.range();
  s.os_cn_rel_bng = geom::relative_bearing(os.pos, os.heading, cn.pos);
  s.cn_os_rel_bng = geom::relative_bearing(cn.pos, cn.heading, os.pos);

  s.os_fore_of_cn = is_fore(s.cn_os_rel_bng);
  s.os_aft_of_cn = is_aft(s.cn_os_rel_bng);
  s.os_port_of_cn = is_port(s.cn_os_rel_bng);
  s.os_star_of_cn = is_starboard(s.cn_os_rel_bng);
  s.cn_fore_of_os = is_fore(s.os_cn_rel_bng);
  s.cn_aft_of_os = is_aft(s.os_cn_rel_bng);
  s.cn_port_of_os = is_port(s.os_cn_rel_bng);
  s.cn_star_of_os = is_starboard(s.os_cn_rel_bng);

  s.rate_of_closure = fwd.rate_of_closure(os.heading, os.speed);
  s.bearing_rate = fwd.bearing_rate(os.heading, os.speed);
  s.os_passes_cn = fwd.beam_passing(os.heading, os.speed);
  s.cn_passes_os = rev.beam_passing(cn.heading, cn.speed);
  s.os_crosses_cn = fwd.line_crossing(os.heading, os.speed);
  s.cn_crosses_os = rev.line_crossing(cn.heading, cn.speed);
  s.os_cpa_dist = fwd.cpa_distance(os.heading, os.speed, kCpaHorizon);
  // A crossing or passing beyond the horizon is no crossing: a course 1 deg off parallel would
  // otherwise "cross astern" a thousand seconds from now and swing the side tests.
  for (cpa::LineCrossing* x : {&s.os_crosses_cn, &s.cn_crosses_os}) {
    if (x->crosses && x->time > kCpaHorizon) *x = cpa::LineCrossing{};
  }
  for (cpa::BeamPassing* b : {&s.os_passes_cn, &s.cn_passes_os}) {
    if (b->passes && b->time > kCpaHorizon) *b = cpa::BeamPassing{};
  }
  return s;
}

double turn_gap(const cpa::Track& os, const cpa::Track& cn, double turn_radius) {
  const geom::Vec2 centre = os.pos + turn_radius * geom::heading_vector(os.heading + 90);
  const double to_line = std::fabs((centre - cn.pos).dot(geom::heading_vector(cn.heading + 90)));
  return std::max(0.0, to_line - turn_radius);
}

void HeadingHistory::add(double t, double heading) {
  if (!samples_.empty() && t < samples_.back().first) samples_.clear();
  samples_.emplace_back(t, heading);
  while (samples_.front().first < t - kHistorySpan) samples_.pop_front();
}

std::optional<double> HeadingHistory::turn_rate() const {
  if (samples_.size() < 2) return std::nullopt;
  const auto& [t0, h0] = samples_.front();
  const auto& [t1, h1] = samples_.back();
  const double span = t1 - t0;
  if (span < kMinRateSpan) return std::nullopt;
  return geom::angle180(h1 - h0) / span;
}

}  // namespace forehand::colregs
