#include "vehicles/density/sweep_report.hpp"

#include <cmath>
#include <cstdio>

#include "geom/angles.hpp"

namespace forehand::vehicles {

namespace {

// Course index nearest a heading, wrapping at 360 (the axis may not cover the whole circle).
int nearest_course(const ivp::Axis& a, double heading) {
  int best = 0;
  for (int i = 1; i < a.n; ++i) {
    if (geom::heading_diff(a.value(i), heading) < geom::heading_diff(a.value(best), heading)) best = i;
  }
  return best;
}

char digit(int peak) { return peak > 9 ? '+' : static_cast<char>('0' + std::max(0, peak)); }

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

}  // namespace

SweepCell least_crowded_near(const ivp::Domain& d, const density::Sweep& s, double heading, double speed) {
  const int lowest = s.peak.minCoeff();
  SweepCell best{-1, -1};
  double best_dc = 0, best_ds = 0;
  for (int i = 0; i < d.course.n; ++i) {
    const double dc = geom::heading_diff(d.course.value(i), heading);
    for (int j = 0; j < d.speed.n; ++j) {
      if (s.peak(i, j) != lowest) continue;
      const double ds = std::fabs(d.speed.value(j) - speed);
      if (best.course_index < 0 || dc < best_dc || (dc == best_dc && ds < best_ds)) {
        best = {i, j};
        best_dc = dc;
        best_ds = ds;
      }
    }
  }
  return best;
}

std::vector<int> spread_indices(const ivp::Axis& a, int count) {
  std::vector<int> out;
  const int k = std::max(1, std::min(count, a.n));
  for (int m = 0; m < k; ++m) {
    const int i = k == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(m) * (a.n - 1) / (k - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

void append_sweep_report(const SweepReportInput& in, std::vector<std::string>& lines) {
  const ivp::Domain& d = in.domain;
  std::string head = "sweep: every " + format("%g s, %g courses x %g speeds, ", in.period, d.course.n, d.speed.n) +
                     format("runs of %g m or %g s", in.distance, in.max_time);
  if (in.sweep == nullptr) {
    lines.push_back(head + "; none yet");
    return;
  }
  lines.push_back(head + format("; last at t=%.1f (%.1f s old), %g published", in.sweep_time, in.now - in.sweep_time,
                                static_cast<double>(in.published)));
  const density::Sweep& s = *in.sweep;
  const SweepCell c = least_crowded_near(d, s, in.heading, in.speed);
  std::string least = format("  least crowded near hdg %.0f: course %g speed %g, peak %g", in.heading,
                             d.course.value(c.course_index), d.speed.value(c.speed_index),
                             s.peak(c.course_index, c.speed_index));
  if (s.closest(c.course_index, c.speed_index) >= 0) least += format(", min range %.1f m", s.min_range(c.course_index, c.speed_index));
  lines.push_back(least);

  const std::vector<int> cols = spread_indices(d.speed, 6);
  const int here = nearest_course(d.course, in.heading);
  std::string at = format("  peak at course %g:", d.course.value(here));
  for (int j : cols) at += format(" %g m/s:%g", d.speed.value(j), s.peak(here, j));
  lines.push_back(at);

  std::string header = "  course\\speed";
  for (int j : cols) header += format(" %4g", d.speed.value(j));
  lines.push_back(header);
  for (int course = 0; course < 360; course += 30) {
    // Only courses the domain covers (within half a step).
    const double half = d.course.n > 1 ? d.course.delta() / 2 : 0.5;
    if (course < d.course.low - half || course > d.course.high + half) continue;
    const int i = nearest_course(d.course, course);
    std::string row = format("  %11g ", course);
    for (int j : cols) {
      row += "    ";
      row += digit(s.peak(i, j));
    }
    lines.push_back(row);
  }
}

}  // namespace forehand::vehicles
