#include "colregs/avd_colregs.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace forehand::colregs {

std::string_view to_string(StepOutcome o) {
  switch (o) {
    case StepOutcome::objective: return "objective";
    case StepOutcome::no_objective: return "no_objective";
    case StepOutcome::no_safe_option: return "no_safe_option";
    case StepOutcome::completed: return "completed";
  }
  return "?";
}

AvdColregs::AvdColregs(ColregsParams p) : p_(std::move(p)), modes_(p_) {}

const cpa::CourseTable& AvdColregs::courses_for(const ivp::Axis& course) {
  if (!courses_ || courses_axis_.low != course.low || courses_axis_.high != course.high ||
      courses_axis_.n != course.n) {
    courses_.emplace(course);
    courses_axis_ = course;
  }
  return *courses_;
}

StepResult AvdColregs::step(const ivp::Domain& d, const cpa::Track& os, const cpa::Track& cn, double t,
                            std::optional<Steering> steering) {
  StepResult r;
  if (completed_) {
    r.outcome = StepOutcome::completed;
    r.message = "completed earlier";
    return r;
  }
  const ContactState s = contact_state(os, cn);
  r.range = s.range;
  if (is_complete(s.range, p_)) {
    completed_ = true;
    std::ostringstream msg;
    msg << "range " << s.range << " m >= 1.1 x completed_dist " << p_.completed_dist << " m";
    r.outcome = StepOutcome::completed;
    r.message = msg.str();
    return r;
  }

  cn_headings_.add(t, cn.heading);
  os_headings_.add(t, os.heading);
  // The steered course counts only while ownship is turning towards it: on a steady heading a
  // new decision (e.g. this contact's own first objective) is not yet a course ownship is on.
  std::optional<Steering> turning_to;
  if (steering) {
    const auto rate = os_headings_.turn_rate();
    const double to_go = geom::angle180(steering->heading - os.heading);
    if (rate && std::fabs(*rate) >= kTurningRate && (*rate > 0) == (to_go > 0)) turning_to = steering;
  }
  modes_.update(s, cn_headings_.turn_rate(), turning_to);
  r.mode = modes_.mode();
  r.submode = modes_.submode();
  r.relevance = relevance(s.range, p_);
  if (!(r.relevance > 0) || !(p_.pwt > 0)) return r;

  ModeObjective of = mode_objective(d, courses_for(d.course), p_, modes_, s);
  r.objective_status = of.status;
  switch (of.status) {
    case ObjectiveStatus::no_mode:
      return r;
    case ObjectiveStatus::no_safe_option:
      r.outcome = StepOutcome::no_safe_option;
      r.message = std::move(of.reason);
      return r;
    case ObjectiveStatus::ok:
    case ObjectiveStatus::relaxed_to_cpa:
      break;
  }
  r.outcome = StepOutcome::objective;
  r.pwt = r.relevance * p_.pwt;
  r.values = std::move(of.values);
  r.constraints = std::move(of.constraints);
  return r;
}

}  // namespace forehand::colregs
