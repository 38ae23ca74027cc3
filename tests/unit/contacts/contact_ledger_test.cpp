#include "contacts/contact_ledger.hpp"

#include <gtest/gtest.h>

namespace forehand::contacts {
namespace {

ContactReport report(const std::string& name, double t, geom::Vec2 pos, double heading, double speed,
                     const std::string& group = "contacts") {
  ContactReport r;
  r.name = name;
  r.group = group;
  r.t = t;
  r.track = {pos, heading, speed};
  return r;
}

struct ExtrapolationCase {
  double dt;        // s since the report
  double expected;  // m travelled north at 2 m/s with decay 15, 30
};

class Extrapolation : public ::testing::TestWithParam<ExtrapolationCase> {};

TEST_P(Extrapolation, FollowsTheDecayRamp) {
  const auto& c = GetParam();
  const ContactReport r = report("abe", 100, {10, 20}, 0, 2);
  const geom::Vec2 p = extrapolate(r, 100 + c.dt, Decay{15, 30});
  EXPECT_NEAR(p.x(), 10, 1e-9);
  EXPECT_NEAR(p.y() - 20, c.expected, 1e-9);
}

// Full speed to 15 s (30 m); then the speed ramps 2 -> 0 over 15 s: 15 m more in total, 45 m,
// reached at 30 s and kept. Half-way down the ramp (22.5 s): 30 + 2 x 7.5 - 7.5^2 / 15 = 41.25.
INSTANTIATE_TEST_SUITE_P(Golden, Extrapolation,
                         ::testing::Values(ExtrapolationCase{-1, 0}, ExtrapolationCase{0, 0},
                                           ExtrapolationCase{10, 20}, ExtrapolationCase{15, 30},
                                           ExtrapolationCase{22.5, 41.25}, ExtrapolationCase{30, 45},
                                           ExtrapolationCase{300, 45}));

TEST(ContactLedger, KeepsTheNewestReportAndDropsStaleOnes) {
  ContactLedger l(LedgerParams{60, {15, 30}});
  EXPECT_TRUE(l.update(report("abe", 10, {0, 0}, 90, 1)));
  EXPECT_FALSE(l.update(report("abe", 9, {5, 5}, 90, 1))) << "an older report replaced a newer one";
  EXPECT_TRUE(l.update(report("ben", 50, {0, 0}, 90, 1)));
  const auto v = l.view("abe", 12);
  ASSERT_TRUE(v);
  EXPECT_DOUBLE_EQ(v->age, 2);
  EXPECT_NEAR(v->now.pos.x(), 2, 1e-9) << "dead-reckoned 2 s east at 1 m/s";
  EXPECT_DOUBLE_EQ(v->report->track.pos.x(), 0);
  EXPECT_EQ(l.drop_stale(70.5), std::vector<std::string>{"abe"});
  EXPECT_FALSE(l.view("abe", 71));
  EXPECT_TRUE(l.view("ben", 71));
  EXPECT_FALSE(l.view("cal", 71));
}

AlertSpec alert(double alert_range, double cpa_range) {
  AlertSpec a;
  a.id = "avdcol_";
  a.alert_range = alert_range;
  a.cpa_range = cpa_range;
  return a;
}

struct AlertCase {
  const char* what;
  geom::Vec2 cn_pos;
  double cn_heading, cn_speed;
  bool applies;
};

class AlertApplies : public ::testing::TestWithParam<AlertCase> {};

// Ownship at the origin heading north at 2 m/s; alert_range 60, cpa_range 70.
TEST_P(AlertApplies, InsideAlertRangeOrClosingInsideCpaRange) {
  const auto& c = GetParam();
  ContactLedger l;
  l.update(report("abe", 0, c.cn_pos, c.cn_heading, c.cn_speed));
  const cpa::Track own{{0, 0}, 0, 2};
  EXPECT_EQ(alert_applies(alert(60, 70), own, *l.view("abe", 0)), c.applies) << c.what;
}

INSTANTIATE_TEST_SUITE_P(Spec73, AlertApplies,
                         ::testing::Values(AlertCase{"inside alert range, opening", {0, -50}, 180, 2, true},
                                           AlertCase{"on the alert range", {60, 0}, 90, 1, true},
                                           AlertCase{"between the ranges, head-on", {0, 65}, 180, 2, true},
                                           AlertCase{"between the ranges, passing wide", {65, 5}, 0, 2, false},
                                           AlertCase{"beyond cpa range, head-on", {0, 75}, 180, 2, false}));

TEST(AlertApplies, GroupFilters) {
  ContactLedger l;
  l.update(report("abe", 0, {0, 10}, 0, 1, "contacts"));
  l.update(report("nelson", 0, {0, 10}, 0, 1, "own"));
  const cpa::Track own{{0, 0}, 0, 2};
  AlertSpec only_own = alert(60, 70);
  only_own.match_groups = {"own"};
  EXPECT_FALSE(alert_applies(only_own, own, *l.view("abe", 0)));
  EXPECT_TRUE(alert_applies(only_own, own, *l.view("nelson", 0)));
  AlertSpec not_contacts = alert(60, 70);
  not_contacts.ignore_groups = {"contacts"};
  EXPECT_FALSE(alert_applies(not_contacts, own, *l.view("abe", 0)));
  EXPECT_TRUE(alert_applies(not_contacts, own, *l.view("nelson", 0)));
}

TEST(AlertTracker, FlagsOnlyTransitions) {
  ContactLedger l(LedgerParams{10, {15, 30}});
  AlertTracker t;
  const std::vector<AlertSpec> alerts{alert(60, 70)};
  const cpa::Track own{{0, 0}, 0, 0};
  l.update(report("abe", 0, {0, 100}, 180, 0));
  EXPECT_TRUE(t.update(alerts, own, l, 0).on.empty());
  l.update(report("abe", 1, {0, 50}, 180, 0));
  auto tr = t.update(alerts, own, l, 1);
  ASSERT_EQ(tr.on.size(), 1u);
  EXPECT_EQ(tr.on[0], (AlertTracker::Key{"abe", "avdcol_"}));
  EXPECT_TRUE(t.update(alerts, own, l, 2).on.empty()) << "a contact staying in range fired twice";
  l.update(report("abe", 3, {0, 100}, 180, 0));
  tr = t.update(alerts, own, l, 3);
  EXPECT_EQ(tr.off.size(), 1u);
  l.update(report("abe", 4, {0, 40}, 180, 0));
  EXPECT_EQ(t.update(alerts, own, l, 4).on.size(), 1u) << "re-entry fires again";
  l.drop_stale(20);
  tr = t.update(alerts, own, l, 20);
  EXPECT_EQ(tr.off.size(), 1u) << "a dropped contact is unalerted";
  EXPECT_EQ(t.count(), 0u);
}

}  // namespace
}  // namespace forehand::contacts
