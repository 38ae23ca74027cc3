#include "ivp/objective.hpp"

#include <cmath>
#include <limits>

namespace forehand::ivp {

namespace {
template <class A>
A rescale(const A& v, double lo, double hi) {
  const double mn = v.minCoeff();
  const double mx = v.maxCoeff();
  if (!(mx > mn)) return v;
  return lo + (v - mn) * ((hi - lo) / (mx - mn));
}
}  // namespace

Line normalized(const Line& v, double lo, double hi) { return rescale(v, lo, hi); }
Grid normalized(const Grid& v, double lo, double hi) { return rescale(v, lo, hi); }

Grid from_course(const Domain& d, const Line& course_values) {
  return course_values.replicate(1, d.speed.n);
}

Grid from_speed(const Domain& d, const Line& speed_values) {
  return speed_values.transpose().replicate(d.course.n, 1);
}

Grid couple(const Domain& d, const Line& course_values, const Line& speed_values, double course_pct) {
  const Line c = normalized(course_values, 0, course_pct);
  const Line s = normalized(speed_values, 0, 100 - course_pct);
  // normalized(from_course(c) + from_speed(s), 0, 100) in one pass: rounding is monotonic, so the
  // grid's extremes are the rounded sums of the parts' extremes and every cell comes out the same.
  const double mn = c.minCoeff() + s.minCoeff();
  const double mx = c.maxCoeff() + s.maxCoeff();
  Grid out(d.course.n, d.speed.n);
  if (!(mx > mn)) {
    for (int si = 0; si < d.speed.n; ++si) out.col(si) = c + s(si);
    return out;
  }
  const double k = 100 / (mx - mn);
  for (int si = 0; si < d.speed.n; ++si) out.col(si) = ((c + s(si)) - mn) * k;
  return out;
}

Decision solve(const Domain& d, const std::vector<Objective>& objectives) {
  Grid total = Grid::Zero(d.course.n, d.speed.n);
  bool any = false;
  for (const auto& of : objectives) {
    if (!(of.pwt > 0) || of.values.rows() != d.course.n || of.values.cols() != d.speed.n) continue;
    const double range = of.values.maxCoeff() - of.values.minCoeff();
    if (range > 100) {
      total += of.pwt * normalized(of.values, 0, 100);
    } else {
      total += of.pwt * of.values;
    }
    any = true;
  }
  Decision best;
  if (!any) return best;
  best.ok = true;
  best.utility = -std::numeric_limits<double>::infinity();
  // The last maximum in (course, speed) order wins ties. Scanned in memory order (speed outer),
  // so a tie goes to the larger course index, then the larger speed index.
  for (int si = 0; si < d.speed.n; ++si) {
    for (int ci = 0; ci < d.course.n; ++ci) {
      const double u = total(ci, si);
      if (u > best.utility || (u == best.utility && ci >= best.course_index)) {
        best.utility = u;
        best.course_index = ci;
        best.speed_index = si;
      }
    }
  }
  best.course = d.course.value(best.course_index);
  best.speed = d.speed.value(best.speed_index);
  return best;
}

}  // namespace forehand::ivp
