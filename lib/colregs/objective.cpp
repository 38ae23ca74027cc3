#include "colregs/objective.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ivp/zaic_peak.hpp"
#include "util/clones.hpp"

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
FOREHAND_AVX2_CLONES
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

namespace {

// The CPA within `horizon` at every grid point, graded from `base` (25: AOF_CPA, 15: AOF_R13).
ivp::Grid graded_cpa(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s, double min_u,
                     double max_u, double horizon, double base) {
  check_table(d, courses);
  return graded(cpa::CpaEngine(s.os.pos, s.cn).cpa_grid(courses, d.speed, horizon), min_u, max_u, base);
}

}  // namespace

ivp::Grid cpa_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                        double min_u, double max_u, double horizon) {
  return graded_cpa(d, courses, s, min_u, max_u, horizon, 25);
}

namespace {

// headon_objective from the CPA grid already computed for it.
ivp::Grid headon_values(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                        const cpa::CpaEngine& engine, const ivp::Grid& cpa, double min_u, double max_u) {
  ivp::Grid out = graded(cpa, min_u, max_u, 25);
  const double r0 = s.range > 0 ? geom::rad_to_deg(-2.0 * std::max(0.0, s.cn.speed) / s.range) : 0.0;
  if (!(r0 < 0)) return out;
  for (int ci = 0; ci < d.course.n; ++ci) {
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      if (!(out(ci, si) > 0)) continue;
      const double r = engine.bearing_rate(u, d.speed.value(si));
      if (r < 0) out(ci, si) += 100 * std::min(1.0, r / r0);
    }
  }
  return out;
}

}  // namespace

ivp::Grid headon_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                           double min_u, double max_u, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  return headon_values(d, courses, s, engine, engine.cpa_grid(courses, d.speed, horizon), min_u, max_u);
}

ivp::Grid overtaking_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                               double min_u, double max_u, double horizon) {
  return graded_cpa(d, courses, s, min_u, max_u, horizon, 15);
}

namespace {

// Courses by their side of `ref`: -1 more than tol to port, +1 more than tol to starboard, else 0.
int side_of(double course, double ref, double tol) {
  const double off = geom::angle180(course - ref);
  return off < -tol ? -1 : off > tol ? 1 : 0;
}

ivp::Mask course_mask(const ivp::Domain& d, double ref, double tol, int forbidden_side) {
  ivp::Mask m(d.course.n, d.speed.n);
  for (int ci = 0; ci < d.course.n; ++ci) m.row(ci).setConstant(side_of(d.course.value(ci), ref, tol) != forbidden_side);
  return m;
}

bool within(const cpa::LineCrossing& x, double horizon) { return x.crosses && x.time <= horizon; }
bool within(const cpa::BeamPassing& b, double horizon) { return b.passes && b.time <= horizon; }

}  // namespace

ivp::Mask no_port_alteration(const ivp::Domain& d, double ref, double tol) { return course_mask(d, ref, tol, -1); }

ivp::Mask within_total_turn(const ivp::Domain& d, double heading, double turned, double max) {
  ivp::Mask m(d.course.n, d.speed.n);
  for (int ci = 0; ci < d.course.n; ++ci) {
    m.row(ci).setConstant(max >= 360 || std::fabs(turned + geom::angle180(d.course.value(ci) - heading)) <= max);
  }
  return m;
}
ivp::Mask no_starboard_alteration(const ivp::Domain& d, double ref, double tol) { return course_mask(d, ref, tol, 1); }

ivp::Mask headon_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s, double ref,
                      double tol, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Mask m = no_port_alteration(d, ref, tol);
  for (int ci = 0; ci < d.course.n; ++ci) {
    if (!m(ci, 0)) continue;
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      const double v = d.speed.value(si);
      const cpa::BeamPassing pass = engine.beam_passing(u, v);
      const bool stbd_to_stbd = within(pass, horizon) && pass.starboard();
      const cpa::LineCrossing x = engine.line_crossing(u, v);
      const bool ahead = s.os_port_of_cn && within(x, horizon) && x.bow();
      m(ci, si) = !stbd_to_stbd && !ahead;
    }
  }
  return m;
}

ivp::Mask giveway_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                       Submode submode, double ref, double tol, double horizon) {
  check_table(d, courses);
  ivp::Mask m = no_port_alteration(d, ref, tol);
  if (submode != Submode::stern) return m;
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  for (int ci = 0; ci < d.course.n; ++ci) {
    if (!m(ci, 0)) continue;
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      const cpa::LineCrossing x = engine.line_crossing(u, d.speed.value(si));
      m(ci, si) = !(within(x, horizon) && x.bow());
    }
  }
  return m;
}

ivp::Mask overtaking_rule(const ivp::Domain& d, const cpa::CourseTable& courses, const ContactState& s,
                          Submode submode, double horizon) {
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Mask m(d.course.n, d.speed.n);
  for (int ci = 0; ci < d.course.n; ++ci) {
    const geom::Vec2 u = courses.unit(ci);
    for (int si = 0; si < d.speed.n; ++si) {
      const double v = d.speed.value(si);
      if (v <= 0) {
        m(ci, si) = true;
        continue;
      }
      const cpa::BeamPassing pass = engine.beam_passing(u, v);
      const bool side_ok = submode == Submode::port ? pass.port() : submode == Submode::starboard ? pass.starboard() : true;
      m(ci, si) = within(pass, horizon) && side_ok;
    }
  }
  return m;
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

namespace {

constexpr double kSpeedSlack = 0.2;  // m/s over the stand-on speed that is not a speed-up

std::string fixed1(double v) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << v;
  return os.str();
}

}  // namespace

ModeObjective mode_objective(const ivp::Domain& d, const cpa::CourseTable& courses, const ColregsParams& p,
                             const ModeClassifier& modes, const ContactState& s) {
  const double min_u = effective_min_util(s.range, p);
  const double max_u = p.max_util_cpa_dist;
  const double ref = modes.has_ref() ? modes.ref_heading() : s.os.heading;
  const double tol = p.port_turn_tolerance;

  ModeObjective out;
  const Mode mode = modes.mode();
  if (mode == Mode::none) return {};
  const bool inextremis = modes.submode() == Submode::inextremis;
  const bool standing_on = (mode == Mode::standon || mode == Mode::standon_ot) && !inextremis;
  // Rule 17(a)(i): the stand-on vessel keeps course and speed while the other gives way: no CPA
  // constraint (it would make it manoeuvre first).
  const bool safety = !standing_on;
  const bool giveway_role = mode == Mode::headon || mode == Mode::giveway || mode == Mode::overtaking;
  const double horizon = mode == Mode::headon || mode == Mode::overtaking ? p.time_on_leg : kCpaHorizon;
  check_table(d, courses);
  const cpa::CpaEngine engine(s.os.pos, s.cn);
  ivp::Grid cpa;  // one CPA grid for the values and every mask
  if (!standing_on) cpa = engine.cpa_grid(courses, d.speed, horizon);

  std::optional<ivp::Constraint> rule;
  switch (mode) {
    case Mode::none:
      return {};
    case Mode::cpa:
      out.values = graded(cpa, min_u, max_u, 25);
      break;
    case Mode::headon:
      out.values = headon_values(d, courses, s, engine, cpa, min_u, max_u);
      rule = ivp::Constraint{ivp::Tier::rule, headon_rule(d, courses, s, ref, tol, horizon),
                             "head-on: starboard, port to port (ref " + fixed1(ref) + ")"};
      break;
    case Mode::giveway:
      out.values = graded(cpa, min_u, max_u, 25);
      rule = ivp::Constraint{ivp::Tier::rule, giveway_rule(d, courses, s, modes.submode(), ref, tol, horizon),
                             std::string("give-way: no port alteration") +
                                 (modes.submode() == Submode::stern ? ", astern" : "") + " (ref " + fixed1(ref) + ")"};
      break;
    case Mode::overtaking:
      out.values = graded(cpa, min_u, max_u, 15);
      rule = ivp::Constraint{ivp::Tier::rule, overtaking_rule(d, courses, s, modes.submode(), horizon),
                             "overtaking: pass on the " + std::string(to_string(modes.submode())) + " side"};
      break;
    case Mode::standon:
    case Mode::standon_ot:
      if (inextremis) {
        out.values = graded(cpa, min_u, max_u, 25);
        const bool to_port = s.cn_port_of_os;  // Rule 17(c): never turn towards the contact's side
        ivp::Mask m = to_port ? no_port_alteration(d, ref, tol) : no_starboard_alteration(d, ref, tol);
        std::string what = std::string("in extremis: no ") + (to_port ? "port" : "starboard") + " alteration";
        if (mode == Mode::standon_ot) {
          // Being overtaken: get out of the overtaker's way, never race it ahead.
          for (int si = 0; si < d.speed.n; ++si) {
            if (d.speed.value(si) > modes.standon_speed() + kSpeedSlack) m.col(si).setConstant(false);
          }
          what += ", no speed-up";
        }
        rule = ivp::Constraint{ivp::Tier::rule, std::move(m), what + " (ref " + fixed1(ref) + ")"};
      } else {
        out.values = standon_objective(d, modes.standon_heading(), modes.standon_speed());
      }
      break;
  }

  ivp::Mask safe;
  if (safety) safe = cpa >= min_u;
  if (safety && !safe.any()) {
    out.status = ObjectiveStatus::no_safe_option;
    out.values = ivp::Grid();
    out.reason = "no safe option: in mode " + std::string(to_string(mode)) +
                 " no course and speed keeps the CPA to the contact at or above " + fixed1(min_u) + " m (range " +
                 fixed1(s.range) + " m)";
    return out;
  }
  out.status = rule && safety && !(rule->allowed && safe).any() ? ObjectiveStatus::relaxed_to_cpa : ObjectiveStatus::ok;
  // In this order: the solver drops the margin before the bound on the total turn.
  if (giveway_role) out.constraints.push_back({ivp::Tier::ample, cpa >= max_u, "CPA >= " + fixed1(max_u) + " m"});
  // Only when it rules something out: a course adds at most 180 deg either way.
  if (!standing_on && modes.has_ref() && std::fabs(modes.turned()) + 180 > p.max_alteration) {
    out.constraints.push_back({ivp::Tier::ample, within_total_turn(d, s.os.heading, modes.turned(), p.max_alteration),
                               "total turn <= " + fixed1(p.max_alteration) + " deg (turned " + fixed1(modes.turned()) + ")"});
  }
  if (rule) out.constraints.push_back(std::move(*rule));
  if (safety) out.constraints.push_back({ivp::Tier::safety, std::move(safe), "CPA >= " + fixed1(min_u) + " m"});
  if (out.values.size() > 0 && out.values.maxCoeff() > 0) out.values = ivp::normalized(out.values, 0, 100);
  return out;
}

}  // namespace forehand::colregs
