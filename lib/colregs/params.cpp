#include "colregs/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace forehand::colregs {

namespace {

[[noreturn]] void reject(const char* field, const std::string& rule, double got) {
  std::ostringstream msg;
  msg << "ColregsParams." << field << " " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}

void finite(const char* field, double v) {
  if (!std::isfinite(v)) reject(field, "must be finite", v);
}

}  // namespace

std::string_view to_string(PwtGrade g) {
  switch (g) {
    case PwtGrade::linear: return "linear";
    case PwtGrade::quadratic: return "quadratic";
    case PwtGrade::quasi: return "quasi";
  }
  return "?";
}

PwtGrade parse_pwt_grade(std::string_view s) {
  if (s == "linear") return PwtGrade::linear;
  if (s == "quadratic") return PwtGrade::quadratic;
  if (s == "quasi") return PwtGrade::quasi;
  throw std::invalid_argument("ColregsParams.pwt_grade must be one of linear, quadratic, quasi (got \"" +
                              std::string(s) + "\")");
}

void ColregsParams::validate() const {
  finite("pwt", pwt);
  finite("pwt_outer_dist", pwt_outer_dist);
  finite("pwt_inner_dist", pwt_inner_dist);
  finite("min_util_cpa_dist", min_util_cpa_dist);
  finite("max_util_cpa_dist", max_util_cpa_dist);
  finite("completed_dist", completed_dist);
  finite("giveway_bow_dist", giveway_bow_dist);
  finite("turn_radius", turn_radius);
  finite("time_on_leg", time_on_leg);
  finite("headon_abs_relbng_thresh", headon_abs_relbng_thresh);
  finite("overtaking_bng_range", overtaking_bng_range);
  finite("port_turn_tolerance", port_turn_tolerance);
  finite("inextremis_range", inextremis_range);
  finite("max_alteration", max_alteration);

  if (pwt < 0) reject("pwt", "must be >= 0", pwt);
  if (pwt_inner_dist < 0) reject("pwt_inner_dist", "must be >= 0", pwt_inner_dist);
  if (pwt_outer_dist < pwt_inner_dist) {
    reject("pwt_outer_dist", "must be >= pwt_inner_dist (" + std::to_string(pwt_inner_dist) + ")", pwt_outer_dist);
  }
  if (completed_dist < pwt_outer_dist) {
    reject("completed_dist", "must be >= pwt_outer_dist (" + std::to_string(pwt_outer_dist) + ")", completed_dist);
  }
  if (min_util_cpa_dist < 0) reject("min_util_cpa_dist", "must be >= 0", min_util_cpa_dist);
  if (!(max_util_cpa_dist > min_util_cpa_dist)) {
    reject("max_util_cpa_dist", "must be > min_util_cpa_dist (" + std::to_string(min_util_cpa_dist) + ")",
           max_util_cpa_dist);
  }
  if (giveway_bow_dist != -1 && (giveway_bow_dist < min_util_cpa_dist || giveway_bow_dist > max_util_cpa_dist)) {
    reject("giveway_bow_dist", "must be -1 (off) or in [min_util_cpa_dist, max_util_cpa_dist]", giveway_bow_dist);
  }
  if (turn_radius < 0) reject("turn_radius", "must be >= 0", turn_radius);
  if (!(time_on_leg > 0)) reject("time_on_leg", "must be > 0", time_on_leg);
  if (headon_abs_relbng_thresh < 0 || headon_abs_relbng_thresh > 90) {
    reject("headon_abs_relbng_thresh", "must be in [0, 90]", headon_abs_relbng_thresh);
  }
  if (overtaking_bng_range < 0 || overtaking_bng_range > 90) {
    reject("overtaking_bng_range", "must be in [0, 90]", overtaking_bng_range);
  }
  if (inextremis_range != -1 && inextremis_range < min_util_cpa_dist) {
    reject("inextremis_range", "must be -1 (auto) or >= min_util_cpa_dist", inextremis_range);
  }
  if (port_turn_tolerance < 0 || port_turn_tolerance > 45) {
    reject("port_turn_tolerance", "must be in [0, 45]", port_turn_tolerance);
  }
  if (max_alteration < 90 || max_alteration > 360) {
    reject("max_alteration", "must be in [90, 360]", max_alteration);
  }
}

}  // namespace forehand::colregs
