#pragma once
// Future traffic density of a straight transit (pTrafficDensity's DensityCounter, thesis
// Algorithm 2): ownship goes straight from where it is to its goal at a candidate speed, every
// contact is dead-reckoned at its reported course and speed, and the peak number of contacts
// within range_limit at once is what a speed costs.
//
// Two methods behind one interface:
//   stepped - Algorithm 2 as the thesis code runs it: samples at t = step, 2 step, ... strictly
//             before arrival, strict "< range_limit"; without its bugs (the closest contact is the
//             one giving the minimum range, the minimum range is not capped at range_limit, the
//             heading conversion uses the exact pi);
//   exact   - continuous time: each contact's in-range interval is the root interval of a
//             quadratic, the peak is the maximum overlap of those open intervals over the transit
//             (0, T), the minimum range is the true closest approach over [0, T].
// Positions are local metres (x east, y north), headings compass degrees, speeds m/s, times s.

#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "geom/angles.hpp"

namespace forehand::density {

/// A contact's last report: where it was and how it was moving.
struct ContactState {
  geom::Vec2 pos{0, 0};  // metres
  double heading = 0;    // compass degrees
  double speed = 0;      // m/s, >= 0
};

/// What one candidate speed predicts.
struct SpeedCount {
  double speed = 0;      // m/s
  int peak = 0;          // most contacts strictly within range_limit at one time
  double peak_time = 0;  // s from now: the first moment of the peak (0 when peak == 0)
  double min_range = std::numeric_limits<double>::infinity();  // closest predicted range to any contact, metres
  int closest = -1;      // index of the contact giving min_range, -1 when no contact or no transit
  double utility = 0;    // filled by DensityCounter (see utility())
};

/// Ownship's straight run to its goal and the contacts relative to it, prepared once for every
/// candidate speed: per contact the relative position r0 = contact - ownship and the velocity v.
class Transit {
 public:
  Transit(const geom::Vec2& own, const geom::Vec2& goal, std::span<const ContactState> contacts);

  double distance() const { return distance_; }          // metres to the goal
  const geom::Vec2& direction() const { return dir_; }  // unit vector to the goal, (0,0) when there
  size_t size() const { return rx.size(); }

  // Structure of arrays, the inner loops of both methods: relative position (m), velocity (m/s),
  // and per contact r0.r0 (m^2), r0.v (m^2/s), v.v (m^2/s^2).
  std::vector<double> rx, ry, vx, vy, rr, rv, vv;

 private:
  double distance_ = 0;
  geom::Vec2 dir_{0, 0};
};

enum class Method { exact, stepped };
/// "exact" | "stepped".
const char* to_string(Method m);
/// Throws std::invalid_argument for any other text.
Method method_from_string(const std::string& s);

/// Counts one candidate speed of a transit.
class Counter {
 public:
  virtual ~Counter() = default;
  virtual Method method() const = 0;
  /// Precondition: speed > 0 and finite (std::invalid_argument otherwise). A transit of zero
  /// length predicts nothing: peak 0, min_range infinite, closest -1.
  virtual SpeedCount count(const Transit& t, double speed) const = 0;
};

/// The exact counter; range_limit > 0 (metres).
std::unique_ptr<Counter> make_exact(double range_limit);
/// The stepped counter; range_limit > 0 (metres), step > 0 (seconds).
std::unique_ptr<Counter> make_stepped(double range_limit, double step);

/// The exact computation for ownship moving along unit vector `dir` at `speed` (>= 0) for
/// `duration` seconds (>= 0): the core shared by the transit counter and the course x speed sweep.
/// `scratch` is reused between calls to avoid allocation.
SpeedCount exact_along(const Transit& t, const geom::Vec2& dir, double speed, double duration, double range_limit,
                       std::vector<double>& scratch);
/// exact_along in two parts, for many speeds along one direction: project() fills p[i] = r0.dir
/// and q[i] = v.dir for every contact (arrays of t.size()); exact_projected() then counts one
/// speed with `scratch` holding 2 t.size() doubles.
void project(const Transit& t, const geom::Vec2& dir, double* p, double* q);
SpeedCount exact_projected(const Transit& t, const double* p, const double* q, double speed, double duration,
                           double range_limit, double* scratch);

/// How a peak becomes a utility: max_utility - penalty x peak, never below floor. With
/// scale_with_contacts, when num_contacts x penalty would reach below the floor, the penalty
/// shrinks to (max_utility - floor) / num_contacts so every extra contact still costs something.
struct UtilityParams {
  double max_utility = 100;
  double penalty = 20;      // utility per contact in range at the peak
  double floor = 0;         // lowest utility
  bool scale_with_contacts = true;
};

/// Throws std::invalid_argument naming the field: every value finite, penalty >= 0, floor < max_utility.
void validate(const UtilityParams& u);
double utility(const UtilityParams& u, int peak, int num_contacts);

/// Candidate speeds speed_step, 2 speed_step, ..., up to max_speed (within 1e-9), counted as
/// integers so 0.1 steps land exactly on 0.1, 0.2, ... 5.0. Both > 0.
std::vector<double> candidate_speeds(double max_speed, double speed_step);

struct CounterParams {
  Method method = Method::exact;
  double range_limit = 100;  // metres
  double step = 1;           // seconds, stepped only
  double max_speed = 5;      // m/s
  double speed_step = 0.1;   // m/s
  UtilityParams utility;
};

/// Throws std::invalid_argument naming the field.
void validate(const CounterParams& p);

/// Every candidate speed of a transit with one method: the DENSITY table.
class DensityCounter {
 public:
  explicit DensityCounter(CounterParams p);
  const CounterParams& params() const { return params_; }
  const std::vector<double>& speeds() const { return speeds_; }
  std::vector<SpeedCount> count(const geom::Vec2& own, const geom::Vec2& goal, std::span<const ContactState> contacts) const;

 private:
  CounterParams params_;
  std::vector<double> speeds_;
  std::unique_ptr<Counter> counter_;
};

}  // namespace forehand::density
