#pragma once
// Objective functions over the course x speed grid and the helm's exact solver.
//
// MOOS-IvP stores piecewise-linear functions and finds the argmax by branch and bound. Our
// domain is a small grid (360 x 26 by default), so each function is kept as its values at
// the grid points: the weighted sum and its argmax are then exact and cost a few
// microseconds, and behaviors can shape functions any way they like.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "ivp/domain.hpp"

namespace forehand::ivp {

/// Values at every grid point: rows are course indices, columns speed indices.
using Grid = Eigen::ArrayXXd;
/// Values along one axis.
using Line = Eigen::ArrayXd;

/// A separable function f(course, speed) = course(ci) + speed(si), kept as its two lines. What
/// couple() and the speed-only or course-only lifts make: the Waypoint and DensityCount
/// functions. Kept apart, the solver needs O(n + m) work instead of O(n x m).
struct Separable {
  Line course;  // one value per course index
  Line speed;   // one value per speed index
};

/// A behavior's function over the grid: any grid, or a separable one. Implicit from both, so a
/// behavior returns whichever it makes.
class Function {
 public:
  Function() = default;
  Function(Grid g) : grid_(std::move(g)) {}  // NOLINT(google-explicit-constructor)
  Function(Separable s) : parts_(std::move(s)), separable_(true) {}  // NOLINT(google-explicit-constructor)

  bool separable() const { return separable_; }
  /// The lines of a separable function (empty lines otherwise).
  const Separable& parts() const { return parts_; }
  /// The values at every grid point (sums the lines of a separable function).
  Grid grid() const;
  /// The grid of a function that is not separable, without a copy (empty for a separable one).
  const Grid& dense() const { return grid_; }
  Eigen::Index rows() const { return separable_ ? parts_.course.size() : grid_.rows(); }
  Eigen::Index cols() const { return separable_ ? parts_.speed.size() : grid_.cols(); }
  double operator()(Eigen::Index ci, Eigen::Index si) const {
    return separable_ ? parts_.course(ci) + parts_.speed(si) : grid_(ci, si);
  }
  double min() const;
  double max() const;

 private:
  Grid grid_;
  Separable parts_;
  bool separable_ = false;
};

/// Which grid points a behavior allows (true = allowed): rows course index, columns speed index.
using Mask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

/// How firmly a constraint holds. When the constraints of all objectives together allow no grid
/// point, the solver drops them tier by tier, weakest first (ample, then rule, then safety), and
/// within a tier from the lowest-priority objective up, until some point is allowed again.
enum class Tier {
  ample = 0,   // a comfortable margin (e.g. a give-way vessel passing at max_util_cpa_dist)
  rule = 1,    // a rule of the road (e.g. never alter to port for a vessel on the starboard side)
  safety = 2,  // no collision (a CPA of at least min_util_cpa_dist)
};

struct Constraint {
  Tier tier = Tier::rule;
  Mask allowed;  // the domain's size
  std::string what;  // for status lines, e.g. "no port alteration (ref 0 deg)"
};

/// A behavior's contribution: utilities over the grid, usually in [0,100], and its priority weight,
/// plus hard constraints on the decision that a weighted sum cannot outvote (several COLREGS
/// obligations then give one manoeuvre that satisfies all of them, not a tug of war).
struct Objective {
  Objective() = default;
  Objective(std::string src, double weight, Function f, std::vector<Constraint> limits = {})
      : source(std::move(src)), pwt(weight), values(std::move(f)), constraints(std::move(limits)) {}

  std::string source;  // behavior name; also the tie-break order (alphabetical, as in MOOS)
  double pwt = 100;
  Function values;
  std::vector<Constraint> constraints;
};

/// Rescales v linearly onto [lo, hi]; a flat function is returned unchanged.
Line normalized(const Line& v, double lo, double hi);
Grid normalized(const Grid& v, double lo, double hi);

/// A course-only function lifted to the grid (constant along speed).
Grid from_course(const Domain& d, const Line& course_values);
/// A speed-only function lifted to the grid (constant along course).
Grid from_speed(const Domain& d, const Line& speed_values);

/// MOOS OF_Coupler: course part normalised to [0, course_pct], speed part to [0, 100 - course_pct],
/// summed over the grid and normalised to [0, 100].
Grid couple(const Domain& d, const Line& course_values, const Line& speed_values, double course_pct = 50);
/// The same function as couple(), kept separable: its two lines, shifted and scaled so that their
/// sum is couple()'s value at every grid point (up to rounding).
Separable couple_parts(const Line& course_values, const Line& speed_values, double course_pct = 50);
/// A speed-only function as a separable one (zero along course).
Separable speed_only(const Domain& d, const Line& speed_values);

struct Decision {
  bool ok = false;      // false when no objective had pwt > 0
  int course_index = 0;
  int speed_index = 0;
  double course = 0;    // degrees
  double speed = 0;     // m/s
  double utility = 0;   // weighted sum at the chosen point
  /// Constraints dropped to find an allowed point, weakest first: "source: what" each.
  std::vector<std::string> relaxed;
};

/// Exact argmax over the grid of sum(pwt_i * f_i). Functions with pwt <= 0 (or NaN) are dropped;
/// a function whose range exceeds 100 is first normalised to [0, 100] (as IvP's Problem::addOF).
/// Ties go to the highest flattened index (course-major), mirroring IvP's upper-index rule, so
/// the result never depends on the order objectives were added. When every function is
/// separable, so is the sum: its course and speed lines are maximised apart, O(n + m).
/// Constraints (of objectives with pwt > 0) limit the argmax to the points every one allows; when
/// none is, they are dropped as Tier says and Decision::relaxed lists them. Constraints whose mask
/// is not the domain's size are ignored.
Decision solve(const Domain& d, const std::vector<Objective>& objectives);

}  // namespace forehand::ivp
