#include "colregs/objective.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ivp/zaic_peak.hpp"

namespace forehand::colregs {

namespace {

void check_table(const ivp::Domain& d, const cpa::CourseTable& courses) {
  if (courses.size() != d.course.n) {
    throw std::invalid_argument("colregs: CourseTable has " + std::to_string(courses.size()) +
                                " courses but the domain has " + std::to_string(d.course.n));
  }
}

double graded(double cpa, double min_u, double max_u, double base) {
  if (cpa < min_u) return 0;
  if (cpa > max_u) return 100;
  return base + (100 - base) * (cpa - min_u) / (max_u - min_u);
}

// cpa_utility / overtaking_utility with a given base (25 or 15) over a whole grid, in place
// (built for AVX2 and for any x86-64, same bits).
__attribute__((target_clones("avx2", "default")))
ivp::Grid graded(ivp::Grid cpa, double min_u, double max_u, double base) {
  for (Eigen::Index k = 0; k < cpa.size(); ++k) cpa(k) = graded(cpa(k), min_u, max_u, base);
  return cpa;
}

// Piecewise-linear interpolation through knots sorted by x.
double interpolate(const std::vector<std::pair<double, double>>& knots, double x) {
  if (x <= knots.front().first) return knots.front().second;
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const auto& [x1, y1] = knots[k];
    if (x <= x1) {
      const auto& [x0, y0] = knots[k - 1];
      return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  return knots.back().second;
}

}  // namespace

double cpa_utility(double cpa, double min_u, double max_u) { return graded(cpa, min_u, max_u, 25); }
double overtaking_utility(double cpa, double min_u, double max_u) { return graded(cpa, min_u, max_u, 15); }

double effective_min_util(double range, const ColregsParams& p) {
  return range <= p.min_util_cpa_dist ? range / 2 : p.min_util_cpa_dist;
}

double relevance(double range, const ColregsParams& p) {
  if (range >= p.pwt_outer_dist) return 0;
  if (range <= p.pwt_inner_dist) return 1;
  const double pct = std::clamp((p.pwt_outer_dist - range) / (p.pwt_outer_dist - p.pwt_inner_dist), 0.0, 1.0);
  switch (p.pwt_grade) {
    case PwtGrade::linear: return pct;
    case PwtGrade::quadratic: return pct * pct;
    case PwtGrade::quasi: return std::pow(pct, 1.5);
  }
  return pct;
}

bool is_complete(double range, const ColregsParams& p) { return range >= 1.1 * p.completed_dist; }

ivp::Grid cpa_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                        double min_u, double max_u, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  return graded(engine.cpa_grid(courses, d.speed, horizon), min_u, max_u, 25);
}

ivp::Grid headon_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                           double min_u, double max_u, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Grid out = graded(engine.cpa_grid(courses, d.speed, horizon), min_u, max_u, 25);
  const double r0 = s.range > 0 ? geom::rad_to_deg(-2.0 * std::max(0.0, s.cn.speed) / s.range) : 0.0;
  for (int ci = 0; ci < d.course.n; ++ci) {
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      const double v = d.speed.value(si);
      if (engine.beam_passing(u, v).starboard() || (s.os_port_of_cn && engine.line_crossing(u, v).bow())) {
        out(ci, si) = 0;
        continue;
      }
      if (r0 < 0 && out(ci, si) > 0) {
        const double r = engine.bearing_rate(u, v);
        if (r < 0) out(ci, si) += 100 * std::min(1.0, r / r0);
      }
    }
  }
  return out;
}

ivp::Grid giveway_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                            Submode submode, double min_u, double max_u, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Grid out = graded(engine.cpa_grid(courses, d.speed, horizon), min_u, max_u, 25);
  if (submode != Submode::stern && submode != Submode::bow) return out;
  for (int ci = 0; ci < d.course.n; ++ci) {
    const geom::Vec2 u = courses.unit(ci);
    const bool starboard_turn = geom::angle180(d.course.value(ci) - s.os.heading) > 0;
    for (int si = 0; si < d.speed.n; ++si) {
      const cpa::LineCrossing x = engine.line_crossing(u, d.speed.value(si));
      const bool ok = submode == Submode::stern ? !x.bow() && (starboard_turn || x.stern())
                                                : !starboard_turn || x.bow();
      if (!ok) out(ci, si) = 0;
    }
  }
  return out;
}

ivp::Grid overtaking_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                               Submode submode, double min_u, double max_u, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Grid out = graded(engine.cpa_grid(courses, d.speed, horizon), min_u, max_u, 15);
  if (submode != Submode::port && submode != Submode::starboard) return out;
  for (int ci = 0; ci < d.course.n; ++ci) {
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      const double v = d.speed.value(si);
      if (v <= 0) continue;  // stopping keeps its utility (AOF_R13)
      const cpa::BeamPassing pass = engine.beam_passing(u, v);
      const bool wrong_side = submode == Submode::port ? pass.starboard() : pass.port();
      if (wrong_side) out(ci, si) = 0;
    }
  }
  return out;
}

ivp::Grid standon_objective(const ivp::Domain& d, double heading, double speed) {
  const ivp::Line course = ivp::zaic_peak(d.course, ivp::ZaicPeak{heading, 20, 160, 75, 0, 100, true});

  const double lo = d.speed.low;
  const double hi = d.speed.high;
  const double summit = std::clamp(speed, lo, hi);
  std::vector<std::pair<double, double>> knots;
  if (summit > lo) knots.emplace_back(lo, 0);
  if (lo < 0.1 && 0.1 < summit) knots.emplace_back(0.1, 50);
  knots.emplace_back(summit, 100);
  if (summit < summit + 0.4 && summit + 0.4 < hi) knots.emplace_back(summit + 0.4, 50);
  if (summit < hi) knots.emplace_back(hi, 0);
  ivp::Line spd(d.speed.n);
  for (int i = 0; i < d.speed.n; ++i) spd(i) = interpolate(knots, d.speed.value(i));

  return ivp::couple(d, course, spd, 50);
}

std::string_view to_string(ObjectiveStatus s) {
  switch (s) {
    case ObjectiveStatus::ok: return "ok";
    case ObjectiveStatus::relaxed_to_cpa: return "relaxed_to_cpa";
    case ObjectiveStatus::no_safe_option: return "no_safe_option";
    case ObjectiveStatus::no_mode: return "no_mode";
  }
  return "?";
}

ModeObjective mode_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ColregsParams& p,
                             const ModeClassifier& modes, const ContactState& s) {
  const double min_u = effective_min_util(s.range, p);
  const double max_u = p.max_util_cpa_dist;
  const auto plain = [&] { return cpa_objective(d, courses, s, min_u, max_u, kCpaHorizon); };

  ivp::Grid shaped;
  bool rule_shaped = false;  // a COLREGS-shaped CPA function that may be relaxed to the plain one
  switch (modes.mode()) {
    case Mode::none:
      return {};
    case Mode::cpa:
      shaped = plain();
      break;
    case Mode::headon:
      shaped = headon_objective(d, courses, s, min_u, max_u, p.time_on_leg);
      rule_shaped = true;
      break;
    case Mode::giveway:
      shaped = giveway_objective(d, courses, s, modes.submode(), min_u, max_u, kCpaHorizon);
      rule_shaped = true;
      break;
    case Mode::overtaking:
      shaped = overtaking_objective(d, courses, s, modes.submode(), min_u, max_u, p.time_on_leg);
      rule_shaped = true;
      break;
    case Mode::standon:
    case Mode::standon_ot:
      shaped = modes.submode() == Submode::inextremis
                   ? plain()
                   : standon_objective(d, modes.standon_heading(), modes.standon_speed());
      break;
  }

  if (shaped.size() > 0 && shaped.maxCoeff() > 0) {
    return {ObjectiveStatus::ok, ivp::normalized(shaped, 0, 100), ""};
  }
  if (rule_shaped) {
    ivp::Grid fallback = plain();
    if (fallback.maxCoeff() > 0) return {ObjectiveStatus::relaxed_to_cpa, ivp::normalized(fallback, 0, 100), ""};
  }
  std::ostringstream why;
  why << "no safe option: in mode " << to_string(modes.mode()) << " no course and speed keeps the CPA to the contact"
      << " at or above " << min_u << " m (range " << s.range << " m)";
  return {ObjectiveStatus::no_safe_option, ivp::Grid(), why.str()};
}

}  // namespace forehand::colregs
