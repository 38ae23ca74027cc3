// Randomised stress test: two-vessel encounters (speeds 1-5 m/s, random courses, both on a
// course to meet within 10 m of each other), both vessels running AvdColregs with the thesis's
// batch 5/6 parameters. Every encounter must end without a collision (CPA < 5 m). Split into
// shards so CTest spreads them over the cores; each shard prints its CPA distribution.
// The default CTest run does the first 100 encounters; FOREHAND_STRESS_ENCOUNTERS=1000 (the
// CTest test long.colregs_stress, label "long", run by scripts/long_tests.sh) does all 1000.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "geom/angles.hpp"
#include "scenarios/support/encounter_run.hpp"

namespace forehand::scenario {
namespace {

constexpr int kDefaultEncounters = 100;
constexpr int kShards = 10;

int encounter_count() {
  const char* n = std::getenv("FOREHAND_STRESS_ENCOUNTERS");
  if (!n) return kDefaultEncounters;
  const int v = std::atoi(n);
  return v > 0 ? v : kDefaultEncounters;
}
constexpr double kCollision = 5;

struct RandomEncounter {
  std::vector<EncounterVessel> vessels;
  double duration = 0;
};

// Both vessels would pass within 10 m of each other at t_meet if neither avoided. Drawn again
// while they would start closer than 150 m (nearly equal courses and speeds start side by side,
// which is formation sailing, not an encounter).
RandomEncounter draw(int index) {
  std::mt19937_64 rng(0xC0115ULL + static_cast<uint64_t>(index));
  std::uniform_real_distribution<double> course(0, 360), speed(1, 5), meet(80, 120), miss(-10, 10);
  const char* names[] = {"alder", "birch"};
  RandomEncounter e;
  do {
    e.vessels.clear();
    const double t_meet = meet(rng);
    for (int i = 0; i < 2; ++i) {
      const double c = std::round(course(rng));
      const double v = std::round(speed(rng) * 10) / 10;
      const geom::Vec2 dir = geom::heading_vector(c);
      const geom::Vec2 side{dir.y(), -dir.x()};
      const geom::Vec2 aim = side * (i == 0 ? miss(rng) / 2 : 0.0);  // the meeting point is the origin
      EncounterVessel ev;
      ev.name = names[i];
      ev.start = aim - dir * (v * t_meet);
      ev.heading = c;
      ev.goal = aim + dir * 400.0;
      ev.speed = v;
      e.vessels.push_back(ev);
    }
    e.duration = t_meet + 120;
  } while ((e.vessels[0].start - e.vessels[1].start).norm() < 150);
  return e;
}

class ColregsStress : public ::testing::TestWithParam<int> {};

TEST_P(ColregsStress, NoCollisionsInRandomEncounters) {
  const int shard = GetParam();
  std::vector<double> cpas;
  for (int i = shard; i < encounter_count(); i += kShards) {
    const RandomEncounter e = draw(i);
    const EncounterResult r = run_encounter(e.vessels, e.duration, AvoidParams{}, true);
    cpas.push_back(r.cpa);
    EXPECT_GE(r.cpa, kCollision) << "encounter " << i << ": courses " << e.vessels[0].heading << "/"
                                 << e.vessels[1].heading << ", speeds " << e.vessels[0].speed << "/"
                                 << e.vessels[1].speed << "; cpa " << r.cpa << " m at t=" << r.cpa_time;
  }
  std::sort(cpas.begin(), cpas.end());
  const auto q = [&](double p) { return cpas[static_cast<size_t>(p * static_cast<double>(cpas.size() - 1))]; };
  std::printf("shard %d: %zu encounters, CPA min %.1f m, 5%% %.1f, median %.1f, 95%% %.1f, max %.1f\n", shard,
              cpas.size(), cpas.front(), q(0.05), q(0.5), q(0.95), cpas.back());
}

INSTANTIATE_TEST_SUITE_P(Shards, ColregsStress, ::testing::Range(0, kShards));

TEST(ColregsStressDraws, AreCollisionCoursesWithoutAvoidance) {
  // The geometry really is dangerous: unaltered, the straight tracks pass within 10 m.
  for (int i = 0; i < 50; ++i) {
    const RandomEncounter e = draw(i);
    const auto& a = e.vessels[0];
    const auto& b = e.vessels[1];
    const geom::Vec2 dp = b.start - a.start;
    const geom::Vec2 dv = geom::velocity(b.heading, b.speed) - geom::velocity(a.heading, a.speed);
    const double t = dv.squaredNorm() > 0 ? std::max(0.0, -dp.dot(dv) / dv.squaredNorm()) : 0;
    EXPECT_LE((dp + dv * t).norm(), 10.0 + 1e-9) << "draw " << i;
  }
}

}  // namespace
}  // namespace forehand::scenario
