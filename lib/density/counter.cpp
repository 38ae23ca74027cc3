#include "density/counter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/clones.hpp"

namespace forehand::density {

namespace {

void require_speed(double speed) {
  if (!(speed > 0) || !std::isfinite(speed)) throw std::invalid_argument("speed must be > 0 and finite");
}

// Small arrays are the common case (a handful of contacts in range): insertion sort beats
// std::sort there and costs nothing to set up.
void sort_small(double* first, double* last) {
  if (last - first > 24) {
    std::sort(first, last);
    return;
  }
  for (double* i = first + 1; i < last; ++i) {
    const double v = *i;
    double* j = i;
    for (; j > first && *(j - 1) > v; --j) *j = *(j - 1);
    *j = v;
  }
}

class ExactCounter final : public Counter {
 public:
  explicit ExactCounter(double range_limit) : range_(range_limit) {}
  Method method() const override { return Method::exact; }
  SpeedCount count(const Transit& t, double speed) const override {
    require_speed(speed);
    if (t.distance() <= 0) return SpeedCount{speed};
    return exact_along(t, t.direction(), speed, t.distance() / speed, range_, scratch_);
  }

 private:
  double range_;
  mutable std::vector<double> scratch_;
};

class SteppedCounter final : public Counter {
 public:
  SteppedCounter(double range_limit, double step) : range_(range_limit), step_(step) {}
  Method method() const override { return Method::stepped; }
  SpeedCount count(const Transit& t, double speed) const override {
    require_speed(speed);
    SpeedCount out{speed};
    if (t.distance() <= 0) return out;
    const double wx_own = speed * t.direction().x();
    const double wy_own = speed * t.direction().y();
    const double r2 = range_ * range_;
    const size_t n = t.size();
    double best2 = std::numeric_limits<double>::infinity();
    // Algorithm 2: i = 1, 2, ... while i < D / speed / step, i.e. every step strictly before arrival.
    const double step_limit = t.distance() / speed / step_;
    for (int64_t k = 1; static_cast<double>(k) < step_limit; ++k) {
      const double time = static_cast<double>(k) * step_;
      int in_range = 0;
      for (size_t i = 0; i < n; ++i) {
        const double dx = t.rx[i] + (t.vx[i] - wx_own) * time;
        const double dy = t.ry[i] + (t.vy[i] - wy_own) * time;
        const double d2 = dx * dx + dy * dy;
        in_range += d2 < r2 ? 1 : 0;
        if (d2 < best2) {
          best2 = d2;
          out.closest = static_cast<int>(i);
        }
      }
      if (in_range > out.peak) {
        out.peak = in_range;
        out.peak_time = time;
      }
    }
    out.min_range = std::sqrt(best2);
    return out;
  }

 private:
  double range_;
  double step_;
};

}  // namespace

Transit::Transit(const geom::Vec2& own, const geom::Vec2& goal, std::span<const ContactState> contacts) {
  const geom::Vec2 d = goal - own;
  distance_ = d.norm();
  if (distance_ > 0) dir_ = d / distance_;
  const size_t n = contacts.size();
  for (auto* v : {&rx, &ry, &vx, &vy, &rr, &rv, &vv}) v->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const ContactState& c = contacts[i];
    const geom::Vec2 r = c.pos - own;
    const geom::Vec2 v = geom::velocity(c.heading, c.speed);
    rx[i] = r.x();
    ry[i] = r.y();
    vx[i] = v.x();
    vy[i] = v.y();
    rr[i] = r.squaredNorm();
    rv[i] = r.dot(v);
    vv[i] = v.squaredNorm();
  }
}

SpeedCount exact_along(const Transit& t, const geom::Vec2& dir, double speed, double duration, double range_limit,
                       std::vector<double>& scratch) {
  const size_t n = t.size();
  scratch.resize(4 * n);
  double* p = scratch.data() + 2 * n;
  double* q = p + n;
  project(t, dir, p, q);
  return exact_projected(t, p, q, speed, duration, range_limit, scratch.data());
}

void project(const Transit& t, const geom::Vec2& dir, double* p, double* q) {
  for (size_t i = 0; i < t.size(); ++i) {
    p[i] = t.rx[i] * dir.x() + t.ry[i] * dir.y();
    q[i] = t.vx[i] * dir.x() + t.vy[i] * dir.y();
  }
}

// Built twice, for AVX2 and for any x86-64, picked at load time: the sweep calls this for every
// cell of the helm's domain. Both give the same bits (no FMA: every operation rounds as written).
FOREHAND_AVX2_CLONES
SpeedCount exact_projected(const Transit& t, const double* p, const double* q, double speed, double duration,
                           double range_limit, double* scratch) {
  SpeedCount out{speed};
  const size_t n = t.size();
  if (n == 0 || !(duration >= 0)) return out;
  double* starts = scratch;
  double* ends = scratch + n;
  const double r2 = range_limit * range_limit;
  const double uu = speed * speed;
  // Pass 1, branch-free so it vectorises: the closest approach of every contact over
  // [0, duration]. Relative motion r(s) = r0 + (v - u dir) s gives |r(s)|^2 = a s^2 + 2 b s + c.
  double* d2 = ends;  // ends is filled only after d2 is read
  for (size_t i = 0; i < n; ++i) {
    const double a = t.vv[i] - 2 * speed * q[i] + uu;
    const double b = t.rv[i] - speed * p[i];
    double s = -b / std::max(a, 1e-12);
    s = std::min(std::max(s, 0.0), duration);
    d2[i] = std::max(0.0, t.rr[i] + s * (2 * b + a * s));
  }
  double best2 = std::numeric_limits<double>::infinity();
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    const double di = d2[i];
    if (di < best2) {
      best2 = di;
      out.closest = static_cast<int>(i);
    }
    if (di < r2) starts[k++] = static_cast<double>(i);  // candidate index, replaced below
  }
  // Pass 2, only contacts that do come strictly inside range_limit: their open root interval.
  size_t m = 0;
  for (size_t j = 0; j < k; ++j) {
    const size_t i = static_cast<size_t>(starts[j]);
    const double a = t.vv[i] - 2 * speed * q[i] + uu;
    const double b = t.rv[i] - speed * p[i];
    double lo = 0, hi = duration;
    if (a > 1e-12) {
      const double root = std::sqrt(std::max(0.0, b * b - a * (t.rr[i] - r2)));
      lo = std::max(lo, (-b - root) / a);
      hi = std::min(hi, (-b + root) / a);
    }
    if (lo < hi) {
      starts[m] = lo;  // m <= j: never overwrites a candidate still to read
      ends[m] = hi;
      ++m;
    }
  }
  k = m;
  out.min_range = std::sqrt(best2);
  if (k == 0) return out;
  sort_small(starts, starts + k);
  sort_small(ends, ends + k);
  // Open intervals: one ending exactly where another starts does not overlap it.
  size_t j = 0;
  for (size_t i = 0; i < k; ++i) {
    while (j < k && ends[j] <= starts[i]) ++j;
    const int inside = static_cast<int>(i + 1 - j);
    if (inside > out.peak) {
      out.peak = inside;
      out.peak_time = starts[i];
    }
  }
  return out;
}

const char* to_string(Method m) { return m == Method::exact ? "exact" : "stepped"; }

Method method_from_string(const std::string& s) {
  if (s == "exact") return Method::exact;
  if (s == "stepped") return Method::stepped;
  throw std::invalid_argument("method '" + s + "' is not exact or stepped");
}

std::unique_ptr<Counter> make_exact(double range_limit) {
  if (!(range_limit > 0) || !std::isfinite(range_limit)) throw std::invalid_argument("range_limit must be > 0");
  return std::make_unique<ExactCounter>(range_limit);
}

std::unique_ptr<Counter> make_stepped(double range_limit, double step) {
  if (!(range_limit > 0) || !std::isfinite(range_limit)) throw std::invalid_argument("range_limit must be > 0");
  if (!(step > 0) || !std::isfinite(step)) throw std::invalid_argument("step must be > 0");
  return std::make_unique<SteppedCounter>(range_limit, step);
}

void validate(const UtilityParams& u) {
  if (!std::isfinite(u.max_utility)) throw std::invalid_argument("max_utility must be finite");
  if (!(u.penalty >= 0) || !std::isfinite(u.penalty)) throw std::invalid_argument("penalty must be >= 0");
  if (!std::isfinite(u.floor) || !(u.floor < u.max_utility)) throw std::invalid_argument("floor must be below max_utility");
}

double utility(const UtilityParams& u, int peak, int num_contacts) {
  double penalty = u.penalty;
  const double span = u.max_utility - u.floor;
  if (u.scale_with_contacts && num_contacts > 0 && penalty * num_contacts > span) penalty = span / num_contacts;
  return std::max(u.floor, u.max_utility - penalty * peak);
}

std::vector<double> candidate_speeds(double max_speed, double speed_step) {
  if (!(max_speed > 0) || !std::isfinite(max_speed)) throw std::invalid_argument("max_speed must be > 0");
  if (!(speed_step > 0) || !std::isfinite(speed_step)) throw std::invalid_argument("speed_step must be > 0");
  const auto n = static_cast<int>(std::floor(max_speed / speed_step + 1e-9));
  if (n < 1) throw std::invalid_argument("speed_step must not exceed max_speed");
  if (n > 100000) throw std::invalid_argument("max_speed / speed_step gives more than 100000 speeds");
  std::vector<double> out;
  out.reserve(static_cast<size_t>(n));
  for (int j = 1; j <= n; ++j) out.push_back(j * speed_step);
  return out;
}

void validate(const CounterParams& p) {
  if (!(p.range_limit > 0) || !std::isfinite(p.range_limit)) throw std::invalid_argument("range_limit must be > 0");
  if (!(p.step > 0) || !std::isfinite(p.step)) throw std::invalid_argument("step must be > 0");
  candidate_speeds(p.max_speed, p.speed_step);
  validate(p.utility);
}

DensityCounter::DensityCounter(CounterParams p) : params_(p) {
  validate(params_);
  speeds_ = candidate_speeds(params_.max_speed, params_.speed_step);
  counter_ = params_.method == Method::exact ? make_exact(params_.range_limit) : make_stepped(params_.range_limit, params_.step);
}

std::vector<SpeedCount> DensityCounter::count(const geom::Vec2& own, const geom::Vec2& goal,
                                              std::span<const ContactState> contacts) const {
  const Transit t(own, goal, contacts);
  std::vector<SpeedCount> out;
  out.reserve(speeds_.size());
  const int n = static_cast<int>(contacts.size());
  for (double s : speeds_) {
    SpeedCount c = counter_->count(t, s);
    c.utility = utility(params_.utility, c.peak, n);
    out.push_back(c);
  }
  return out;
}

}  // namespace forehand::density
