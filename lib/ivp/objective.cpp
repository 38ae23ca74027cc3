#include "ivp/objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "ivp/all_finite.hpp"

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

Separable couple_parts(const Line& course_values, const Line& speed_values, double course_pct) {
  Line c = normalized(course_values, 0, course_pct);
  Line s = normalized(speed_values, 0, 100 - course_pct);
  const double c_min = c.minCoeff();
  const double s_min = s.minCoeff();
  const double mn = c_min + s_min;
  const double mx = c.maxCoeff() + s.maxCoeff();
  if (!(mx > mn)) return {std::move(c), std::move(s)};
  const double k = 100 / (mx - mn);
  return {(c - c_min) * k, (s - s_min) * k};
}

Separable speed_only(const Domain& d, const Line& speed_values) { return {Line::Zero(d.course.n), speed_values}; }

Grid Function::grid() const {
  if (!separable_) return grid_;
  Grid out(parts_.course.size(), parts_.speed.size());
  for (Eigen::Index si = 0; si < out.cols(); ++si) out.col(si) = parts_.course + parts_.speed(si);
  return out;
}

double Function::min() const {
  if (!separable_) return grid_.size() ? grid_.minCoeff() : 0.0;
  return parts_.course.size() && parts_.speed.size() ? parts_.course.minCoeff() + parts_.speed.minCoeff() : 0.0;
}

double Function::max() const {
  if (!separable_) return grid_.size() ? grid_.maxCoeff() : 0.0;
  return parts_.course.size() && parts_.speed.size() ? parts_.course.maxCoeff() + parts_.speed.maxCoeff() : 0.0;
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

namespace {
bool usable(const Domain& d, const Objective& of) {
  return of.pwt > 0 && of.values.rows() == d.course.n && of.values.cols() == d.speed.n;
}

// The last maximum of a finite line: the highest index holding it.
Eigen::Index last_max(const Line& v) {
  const double top = v.maxCoeff();
  Eigen::Index i = v.size() - 1;
  while (i > 0 && v(i) != top) --i;
  return i;
}

// Every function separable: the sum is course(ci) + speed(si), maximised line by line. The
// last maximum of each line is the grid's last maximum in (course, speed) order, the rule below.
// Returns nullopt when a line is not finite, for the cell-by-cell rules.
std::optional<Decision> solve_separable(const Domain& d, const std::vector<Objective>& objectives) {
  Line course = Line::Zero(d.course.n);
  Line speed = Line::Zero(d.speed.n);
  for (const auto& of : objectives) {
    if (!usable(d, of)) continue;
    const Separable& p = of.values.parts();
    const double range = of.values.max() - of.values.min();
    if (range > 100) {  // normalised to [0, 100]: both lines shifted to 0 and scaled alike
      const double k = of.pwt * (100 / range);
      course += (p.course - p.course.minCoeff()) * k;
      speed += (p.speed - p.speed.minCoeff()) * k;
    } else {
      course += of.pwt * p.course;
      speed += of.pwt * p.speed;
    }
  }
  if (!all_finite(course) || !all_finite(speed)) return std::nullopt;
  Decision best;
  best.ok = true;
  best.course_index = static_cast<int>(last_max(course));
  best.speed_index = static_cast<int>(last_max(speed));
  best.utility = course(best.course_index) + speed(best.speed_index);
  best.course = d.course.value(best.course_index);
  best.speed = d.speed.value(best.speed_index);
  return best;
}
}  // namespace

namespace {

struct Held {
  const Objective* of;
  const Constraint* c;
};

// The constraints in force, in the order they are dropped: weakest tier first, then the lowest
// priority, then the source name (so the order never depends on the order of the objectives).
std::vector<Held> held_constraints(const Domain& d, const std::vector<Objective>& objectives) {
  std::vector<Held> out;
  for (const auto& of : objectives) {
    if (!usable(d, of)) continue;
    for (const auto& c : of.constraints) {
      if (c.allowed.rows() == d.course.n && c.allowed.cols() == d.speed.n) out.push_back({&of, &c});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Held& a, const Held& b) {
    if (a.c->tier != b.c->tier) return a.c->tier < b.c->tier;
    if (a.of->pwt != b.of->pwt) return a.of->pwt < b.of->pwt;
    return a.of->source < b.of->source;
  });
  return out;
}

// The points allowed by held[from..]; drops constraints from the front until one is allowed.
Mask allowed_points(const Domain& d, const std::vector<Held>& held, std::vector<std::string>& relaxed) {
  for (size_t from = 0; from < held.size(); ++from) {
    Mask all = Mask::Constant(d.course.n, d.speed.n, true);
    for (size_t k = from; k < held.size(); ++k) all = all && held[k].c->allowed;
    if (all.any()) return all;
    relaxed.push_back(held[from].of->source + ": " + held[from].c->what);
  }
  return Mask::Constant(d.course.n, d.speed.n, true);
}

// Sets every point `allowed` rules out to -inf, in place (select() would build a second grid). The
// mask is read as bytes (a bool is one byte, 0 or 1): GCC 12 vectorises a select on unsigned char
// loads but not on bool loads, and this file is built to vectorise (lib/CMakeLists.txt).
void sink_disallowed(Grid& total, const Mask& allowed) {
  double* t = total.data();
  const auto* a = reinterpret_cast<const unsigned char*>(allowed.data());
  const Eigen::Index n = total.size();
  const double sunk = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double v = t[k];
    t[k] = a[k] != 0 ? v : sunk;
  }
}

Decision decision_at(const Domain& d, const Grid& total, int ci, int si) {
  Decision best;
  best.ok = true;
  best.utility = total(ci, si);
  best.course_index = ci;
  best.speed_index = si;
  best.course = d.course.value(ci);
  best.speed = d.speed.value(si);
  return best;
}

}  // namespace

Decision solve(const Domain& d, const std::vector<Objective>& objectives) {
  bool any = false;
  bool all_separable = true;
  bool constrained = false;
  for (const auto& of : objectives) {
    if (!usable(d, of)) continue;
    any = true;
    all_separable = all_separable && of.values.separable();
    constrained = constrained || !of.constraints.empty();
  }
  if (!any) return Decision{};
  if (all_separable && !constrained) {
    if (auto best = solve_separable(d, objectives)) return *best;
  }
  Grid total = Grid::Zero(d.course.n, d.speed.n);
  for (const auto& of : objectives) {
    if (!usable(d, of)) continue;
    if (of.values.separable() && !(of.values.max() - of.values.min() > 100)) {
      // Added column by column: the same sums as the grid's, without building it.
      const Separable& p = of.values.parts();
      for (int si = 0; si < d.speed.n; ++si) total.col(si) += of.pwt * (p.course + p.speed(si));
      continue;
    }
    const Grid materialised = of.values.separable() ? of.values.grid() : Grid();
    const Grid& values = of.values.separable() ? materialised : of.values.dense();
    const double range = values.maxCoeff() - values.minCoeff();
    if (range > 100) {
      total += of.pwt * normalized(values, 0, 100);
    } else {
      total += of.pwt * values;
    }
  }
  // The last maximum in (course, speed) order wins ties: the highest course index holding the
  // maximum, then its highest speed index. Row maxima first (a vectorised pass over the
  // column-major grid), then two short scans, instead of a branchy scan of every cell.
  if (!all_finite(total)) return argmax_scan(d, total);  // NaN / inf: the cell-by-cell rules
  if (constrained) {
    std::vector<std::string> relaxed;
    const Mask allowed = allowed_points(d, held_constraints(d, objectives), relaxed);
    // Disallowed points sink below every allowed one; the same last-maximum rule then applies.
    // In place: the point chosen is an allowed one (allowed_points never allows none), whose sum
    // is left as it was.
    sink_disallowed(total, allowed);
    const int ci = static_cast<int>(last_max(total.rowwise().maxCoeff()));
    const int si = static_cast<int>(last_max(total.row(ci).transpose()));
    Decision best = decision_at(d, total, ci, si);
    best.relaxed = std::move(relaxed);
    return best;
  }
  const int ci = static_cast<int>(last_max(total.rowwise().maxCoeff()));
  const int si = static_cast<int>(last_max(total.row(ci).transpose()));
  return decision_at(d, total, ci, si);
}

}  // namespace forehand::ivp
