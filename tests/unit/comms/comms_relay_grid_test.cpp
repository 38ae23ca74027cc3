// The grid search of CommsRelay against every-vessel search (Search::all_pairs) on random fleets:
// the relays must be the same, in the same order, for every parameter case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "comms/comms_relay.hpp"

namespace forehand::comms {
namespace {

struct GridCase {
  const char* name;
  CommsParams params;
  double area;        // m, side of the square the vessels roam
  bool on_boundaries; // positions on whole multiples of comms_range (cell boundaries), ranges exactly at the limit
};

// gtest names a failing case by this, not by its bytes.
void PrintTo(const GridCase& c, std::ostream* os) { *os << c.name; }

std::string vessel_name(int i) { return "v" + std::to_string(100 + i); }

CommsParams with(double comms_range, double critical_range, double stale_time, double min_rpt_interval, bool groups) {
  CommsParams p;
  p.comms_range = comms_range;
  p.critical_range = critical_range;
  p.stale_time = stale_time;
  p.min_rpt_interval = min_rpt_interval;
  p.groups = groups;
  return p;
}

CommsParams stealthy() {
  CommsParams p = with(150, 20, 3, -1, false);
  p.stealth = {{vessel_name(1), 0.1}, {vessel_name(2), 0.5}};
  p.earange = {{vessel_name(3), 10}, {vessel_name(4), 2.5}};
  return p;
}

// Runs both relays on one random stream of reports: 60 vessels, some silent for a while (stale,
// and forgotten after 20 x stale_time), one relays() call per second. Returns the relay count.
size_t compare_on_random_fleet(const GridCase& c, unsigned seed) {
  CommsRelay grid(c.params, Search::grid);
  CommsRelay brute(c.params, Search::all_pairs);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-c.area / 2, c.area / 2);
  std::uniform_int_distribution<int> coin(0, 9);
  constexpr int kVessels = 60;
  std::vector<std::pair<double, double>> xy(kVessels);
  for (auto& p : xy) p = {pos(rng), pos(rng)};
  const double cell = std::max({1.0, c.params.critical_range, c.params.comms_range});
  size_t relays = 0;
  for (int step = 1; step <= 120; ++step) {
    const double now = step;
    for (int i = 0; i < kVessels; ++i) {
      // Vessels 0-9 fall silent from t = 20 to 60 (stale, then forgotten when stale_time is short).
      if (i < 10 && step > 20 && step < 60) continue;
      if (coin(rng) == 0) continue;  // an occasional missed report
      auto& [x, y] = xy[i];
      x += pos(rng) / 20;
      y += pos(rng) / 20;
      if (c.on_boundaries) {  // snap to cell corners and to exact comms_range offsets
        x = std::round(x / cell) * cell;
        y = std::round(y / cell) * cell;
      }
      const Report r{vessel_name(i), i % 3 == 0 ? "red" : "blue", now, x, y, 90, 2};
      EXPECT_EQ(grid.add(r, now), brute.add(r, now));
    }
    const auto g = grid.relays(now);
    const auto b = brute.relays(now);
    EXPECT_EQ(g.size(), b.size()) << c.name << " at t = " << now;
    for (size_t k = 0; k < std::min(g.size(), b.size()); ++k) {
      EXPECT_EQ(g[k].first, b[k].first) << c.name << " relay " << k << " at t = " << now;
      EXPECT_EQ(g[k].second.name, b[k].second.name) << c.name << " relay " << k << " at t = " << now;
      EXPECT_EQ(g[k].second.t, b[k].second.t) << c.name << " relay " << k << " at t = " << now;
    }
    EXPECT_EQ(grid.stale(now), brute.stale(now)) << c.name << " at t = " << now;
    relays += b.size();
    if (::testing::Test::HasFailure()) return relays;
  }
  return relays;
}

class CommsRelayGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(CommsRelayGrid, SameRelaysAsEveryVesselSearch) {
  const GridCase& c = GetParam();
  size_t total = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) total += compare_on_random_fleet(c, seed);
  EXPECT_GT(total, 100u) << "the case relays too little to compare";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CommsRelayGrid,
    ::testing::Values(GridCase{"thesis", with(500, 30, 5, -1, false), 4000, false},
                      GridCase{"short_range_big_area", with(100, 30, 5, -1, false), 5000, false},
                      GridCase{"unlimited", with(-1, 30, 5, -1, false), 5000, false},
                      GridCase{"critical_only", with(0, 200, 5, -1, false), 3000, false},
                      GridCase{"critical_beyond_comms", with(50, 120, 5, -1, true), 3000, false},
                      GridCase{"groups_and_interval", with(300, 10, 5, 2.5, true), 3000, false},
                      GridCase{"never_stale", with(200, 30, -1, -1, false), 3000, false},
                      GridCase{"forget_fast", with(200, 30, 1, -1, false), 3000, false},
                      GridCase{"stealth_and_earange", stealthy(), 3000, false},
                      GridCase{"on_cell_boundaries", with(100, 30, 5, -1, false), 1500, true},
                      GridCase{"on_boundaries_critical", with(0, 100, 5, -1, false), 1500, true}),
    [](const auto& tp) { return std::string(tp.param.name); });

}  // namespace
}  // namespace forehand::comms
