// The grid pair search of EncounterDetector against every-pair search (PairSearch::all_pairs) on
// random fleets: the same events, bit for bit, and the same totals, for every case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "encounter/encounter_detector.hpp"

namespace forehand::encounter {
namespace {

struct FleetCase {
  const char* name;
  EncounterParams params;
  int vessels;
  double area;          // m, side of the square they start in
  double period;        // s between a vessel's reports
  bool gaps;            // some vessels fall silent for longer than max_gap, some start late
  bool on_boundaries;   // every vessel moves along a grid cell boundary line
  bool jumps;           // one vessel jumps 20 km and back (a box too big for the grid)
  double jitter;        // s: reports arrive shuffled within this window (< max_gap, as documented)
};

// gtest names a failing case by this, not by its bytes.
void PrintTo(const FleetCase& c, std::ostream* os) { *os << c.name; }

EncounterParams params(double encounter, double near, double collision, double swing, double max_gap,
                       std::vector<std::string> ignore = {}) {
  EncounterParams p;
  p.encounter_range = encounter;
  p.near_miss_range = near;
  p.collision_range = collision;
  p.swing_range = swing;
  p.max_gap = max_gap;
  p.ignore_groups = std::move(ignore);
  return p;
}

// Every report of a random fleet over 600 s, in arrival order.
std::vector<Report> random_reports(const FleetCase& c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const double cell = 2 * (c.params.encounter_range + c.params.swing_range + 1);  // the detector's cell side
  std::vector<Report> out;
  for (int i = 0; i < c.vessels; ++i) {
    const std::string name = "v" + std::to_string(100 + i);
    double x = (unit(rng) - 0.5) * c.area, y = (unit(rng) - 0.5) * c.area;
    double heading = unit(rng) * 360;
    const double speed = 1 + 4 * unit(rng);
    if (c.on_boundaries) {
      x = std::round(x / cell) * cell;
      heading = unit(rng) < 0.5 ? 0 : 180;  // along x = k * cell
    }
    const double start = c.gaps && i % 5 == 0 ? 100 * unit(rng) : 0;
    const double silent_from = c.gaps && i % 4 == 1 ? 200 + 100 * unit(rng) : 1e9;
    const double silent_for = 3 * c.params.max_gap;  // longer than max_gap: a hole in the track
    for (double t = start + c.period * unit(rng); t < 600; t += c.period * (0.8 + 0.4 * unit(rng))) {
      if (!c.on_boundaries) heading += (unit(rng) - 0.5) * 20;
      const double rad = heading * M_PI / 180;
      x += std::sin(rad) * speed * c.period;
      y += std::cos(rad) * speed * c.period;
      if (t > silent_from && t < silent_from + silent_for) continue;
      double rx = x;
      if (c.jumps && i == 0 && t > 300 && t < 303) rx += 20000;
      out.push_back(Report{name, i % 3 == 0 ? "red" : "blue", t, rx, y, heading, speed});
      if (unit(rng) < 0.02) out.push_back(out.back());  // a duplicate, which both must refuse
    }
  }
  // Arrival order: by time, shuffled within `jitter` seconds.
  std::vector<double> arrival(out.size());
  for (size_t k = 0; k < out.size(); ++k) arrival[k] = out[k].t + c.jitter * unit(rng);
  std::vector<size_t> order(out.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t l, size_t r) { return arrival[l] < arrival[r]; });
  std::vector<Report> sorted;
  for (size_t k : order) sorted.push_back(out[k]);
  return sorted;
}

void expect_same(const Event& g, const Event& b, const std::string& where) {
  EXPECT_EQ(g.a, b.a) << where;
  EXPECT_EQ(g.b, b.b) << where;
  EXPECT_EQ(g.cpa, b.cpa) << where;
  EXPECT_EQ(g.t_cpa, b.t_cpa) << where;
  EXPECT_EQ(g.event_class, b.event_class) << where;
  EXPECT_EQ(g.x, b.x) << where;
  EXPECT_EQ(g.y, b.y) << where;
}

void expect_same(const Tally& g, const Tally& b, const std::string& what) {
  EXPECT_EQ(g.count, b.count) << what;
  EXPECT_EQ(g.cpa_sum, b.cpa_sum) << what;  // bit for bit: the pairs are advanced in the same order
}

// Returns the number of events.
int compare_on_random_fleet(const FleetCase& c, unsigned seed) {
  EncounterDetector grid(c.params, PairSearch::grid);
  EncounterDetector brute(c.params, PairSearch::all_pairs);
  int events = 0;
  for (const Report& r : random_reports(c, seed)) {
    EXPECT_EQ(grid.add(r), brute.add(r));
    const auto g = grid.take_events();
    const auto b = brute.take_events();
    const std::string where = std::string(c.name) + " seed " + std::to_string(seed) + " after " + r.name + " at t = " +
                              std::to_string(r.t);
    EXPECT_EQ(g.size(), b.size()) << where;
    for (size_t k = 0; k < std::min(g.size(), b.size()); ++k) expect_same(g[k], b[k], where);
    events += static_cast<int>(b.size());
    if (::testing::Test::HasFailure()) return events;
  }
  const Totals& g = grid.totals();
  const Totals& b = brute.totals();
  expect_same(g.events, b.events, "events");
  expect_same(g.encounters, b.encounters, "encounters");
  expect_same(g.near_misses, b.near_misses, "near misses");
  expect_same(g.collisions, b.collisions, "collisions");
  EXPECT_EQ(g.worst_collision.has_value(), b.worst_collision.has_value());
  return events;
}

class EncounterDetectorGrid : public ::testing::TestWithParam<FleetCase> {};

TEST_P(EncounterDetectorGrid, SameEventsAsEveryPairSearch) {
  const FleetCase& c = GetParam();
  int events = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) events += compare_on_random_fleet(c, seed);
  EXPECT_GT(events, 10) << "the case has too few events to compare";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EncounterDetectorGrid,
    ::testing::Values(
        FleetCase{"thesis_ranges", params(70, 15, 5, 1, 10), 40, 2000, 0.5, false, false, false, 0},
        FleetCase{"moos_defaults", params(20, 6, 3, 1, 10), 40, 1000, 0.5, false, false, false, 0},
        FleetCase{"gaps_and_late_starts", params(70, 15, 5, 1, 10), 40, 2000, 0.5, true, false, false, 0},
        FleetCase{"short_max_gap", params(50, 10, 5, 1, 1.2), 40, 1500, 1.0, true, false, false, 0},
        FleetCase{"no_hysteresis", params(40, 10, 5, 0, 10), 40, 1500, 0.5, false, false, false, 0},
        FleetCase{"wide_hysteresis", params(40, 10, 5, 25, 10), 40, 1500, 0.5, false, false, false, 0},
        FleetCase{"ignore_groups", params(70, 15, 5, 1, 10, {"blue"}), 40, 2000, 0.5, true, false, false, 0},
        FleetCase{"on_cell_boundaries", params(70, 15, 5, 1, 10), 40, 1500, 0.5, false, true, false, 0},
        FleetCase{"a_jump_across_the_grid", params(70, 15, 5, 1, 10), 40, 2000, 0.5, true, false, true, 0},
        FleetCase{"arrivals_shuffled", params(70, 15, 5, 1, 10), 40, 2000, 0.5, true, false, false, 3}),
    [](const auto& tp) { return std::string(tp.param.name); });

}  // namespace
}  // namespace forehand::encounter
