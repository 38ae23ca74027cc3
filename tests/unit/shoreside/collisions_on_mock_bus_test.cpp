// The collision detector alone on a MockBus: two vessels' node reports passing 3 m apart give one
// ENCOUNTER of class collision with its running totals; a report that does not decode is counted.
#include <fhmsg/encounter_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <gtest/gtest.h>

#include "clock/clock.hpp"
#include "shoreside/collisions/collisions_app.hpp"
#include "unit/support/mock_bus.hpp"
#include "unit/support/node_report.hpp"

namespace forehand::shoreside {
namespace {

fhmsg::node_report_t report(const std::string& name, double t, double x, double y) {
  return test_support::node_report(name, t, x, y, 2);
}

TEST(CollisionsOnMockBus, APassThreeMetresApartIsOneCollision) {
  CollisionsConfig c;
  c.params.encounter_range = 50;
  c.params.near_miss_range = 10;
  c.params.collision_range = 5;
  CollisionsApp app(c);
  test_support::MockBus bus("shoreside");
  app.attach(bus);
  // abe goes east along y = 0, ben west along y = 3: closest 3 m apart at t = 50.
  for (int i = 0; i <= 100; ++i) {
    const double t = i;
    bus.set_time(t);
    ASSERT_TRUE(bus.inject("NODE_REPORT", report("abe", t, -100 + 2 * t, 0)));
    ASSERT_TRUE(bus.inject("NODE_REPORT", report("ben", t, 100 - 2 * t, 3)));
    app.iterate(t);
  }
  const auto events = bus.sent_on<fhmsg::encounter_t>("ENCOUNTER");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].a, "abe");
  EXPECT_EQ(events[0].b, "ben");
  EXPECT_NEAR(events[0].cpa, 3.0, 1e-9);
  EXPECT_EQ(events[0].event_class, "collision");
  EXPECT_EQ(events[0].collisions, 1);
  EXPECT_EQ(events[0].encounters, 1);
  EXPECT_EQ(events[0].utime, 50'000'000);

  ASSERT_TRUE(bus.inject_raw("NODE_REPORT", {0, 1, 2}));
  EXPECT_EQ(bus.garbled(), 1);
}

}  // namespace
}  // namespace forehand::shoreside
