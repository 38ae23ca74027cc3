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

namespace {
// Cell by cell, skipping NaN: the reference rule solve() follows with a faster path for finite grids.
Decision argmax_scan(const Domain& d, const Grid& total) {
  Decision best;
  best.ok = true;
  best.utility = -std::numeric_limits<double>::infinity();
  for (int ci = 0; ci < d.course.n; ++ci) {
    for (int si = 0; si < d.speed.n; ++si) {
      const double u = total(ci, si);
      if (u >= best.utility) {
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
}  // namespace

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
  // The last maximum in (course, speed) order wins ties: the highest course index holding the
  // maximum, then its highest speed index. Row maxima first (a vectorised pass over the
  // column-major grid), then two short scans, instead of a branchy scan of every cell.
  if (!total.allFinite()) return argmax_scan(d, total);  // NaN / inf: the cell-by-cell rules
  const Line row_max = total.rowwise().maxCoeff();
  const double top = row_max.maxCoeff();
  int ci = d.course.n - 1;
  while (ci > 0 && row_max(ci) != top) --ci;
  int si = d.speed.n - 1;
  while (si > 0 && total(ci, si) != top) --si;
  best.utility = top;
  best.course_index = ci;
  best.speed_index = si;
  best.course = d.course.value(best.course_index);
  best.speed = d.speed.value(best.speed_index);
  return best;
}

}  // namespace forehand::ivp
