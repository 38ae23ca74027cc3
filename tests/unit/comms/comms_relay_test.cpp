#include "comms/comms_relay.hpp"

#include <gtest/gtest.h>

#include "unit/support/expect_invalid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace forehand::comms {
namespace {

Report at(const std::string& name, double t, double x, double y, const std::string& group = "") {
  return Report{name, group, t, x, y, 90, 2};
}

// (receiver, sender) of each relay, to compare without the report bodies.
std::vector<std::pair<std::string, std::string>> routes(const std::vector<std::pair<std::string, Report>>& relays) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [to, r] : relays) out.emplace_back(to, r.name);
  return out;
}

using Routes = std::vector<std::pair<std::string, std::string>>;

// ---- range, critical range and groups ---------------------------------------------------------

struct RangeCase {
  const char* name;
  double distance;  // receiver due east of the sender, m
  bool groups;      // groups rule on, with sender "blue" and receiver "red"
  bool relayed;
};

class CommsRelayRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(CommsRelayRange, Golden) {
  // Defaults: comms_range 100, critical_range 30.
  const auto& c = GetParam();
  CommsParams p;
  p.groups = c.groups;
  CommsRelay relay(p);
  relay.add(at("rx", 0, c.distance, 0, "red"), 0);
  relay.relays(0);  // rx's own first report: no one else to tell
  relay.add(at("tx", 1, 0, 0, "blue"), 1);
  const Routes want = c.relayed ? Routes{{"rx", "tx"}} : Routes{};
  EXPECT_EQ(routes(relay.relays(1)), want);
  EXPECT_EQ(within_comms(p, at("tx", 1, 0, 0, "blue"), at("rx", 0, c.distance, 0, "red")),
            c.relayed && c.distance > p.critical_range);
}

INSTANTIATE_TEST_SUITE_P(Golden, CommsRelayRange,
                         ::testing::Values(RangeCase{"WellInside", 50, false, true},
                                           RangeCase{"AtCommsRange", 100, false, true},  // <= comms_range
                                           RangeCase{"JustBeyond", 100.5, false, false},
                                           RangeCase{"FarAway", 1000, false, false},
                                           RangeCase{"OtherGroupInRange", 50, true, false},
                                           RangeCase{"OtherGroupAtCritical", 30, true, true},  // critical wins
                                           RangeCase{"OtherGroupInsideCritical", 10, true, true}),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(CommsRelayRange, SameGroupIsCaseInsensitive) {
  CommsParams p;
  p.groups = true;
  EXPECT_TRUE(within_comms(p, at("a", 0, 0, 0, "Blue"), at("b", 0, 50, 0, "blue")));
  EXPECT_FALSE(within_comms(p, at("a", 0, 0, 0, "blue"), at("b", 0, 50, 0, "red")));
}

TEST(CommsRelayRange, NoLimitAndZeroRange) {
  CommsParams p;
  p.comms_range = -1;  // MOOS "nolimit"
  EXPECT_TRUE(within_comms(p, at("a", 0, 0, 0), at("b", 0, 1e6, 0)));
  p.comms_range = 0;  // nothing passes on range; critical_range still relays
  EXPECT_FALSE(within_comms(p, at("a", 0, 0, 0), at("b", 0, 0.001, 0)));
  CommsRelay relay(p);
  relay.add(at("a", 0, 0, 0), 0);
  relay.add(at("b", 0, 25, 0), 0);
  relay.add(at("c", 0, 0, 45), 0);
  // a-b 25 (critical), a-c 45, b-c sqrt(25^2 + 45^2) = 51.5: only a <-> b.
  EXPECT_EQ(routes(relay.relays(0)), (Routes{{"b", "a"}, {"a", "b"}}));
}

TEST(CommsRelayRange, StealthAndEarangeScaleTheRange) {
  // tx stealth 0.5 and rx earange 1.5: effective range 100 x 0.5 x 1.5 = 75 for tx -> rx; the
  // other direction is 100 x 1 x 1 = 100. At 80 m: rx hears nothing from tx, tx hears rx.
  CommsParams p;
  p.stealth = {{"tx", 0.5}};
  p.earange = {{"rx", 1.5}};
  EXPECT_FALSE(within_comms(p, at("tx", 0, 0, 0), at("rx", 0, 80, 0)));
  EXPECT_TRUE(within_comms(p, at("tx", 0, 0, 0), at("rx", 0, 75, 0)));
  EXPECT_TRUE(within_comms(p, at("rx", 0, 80, 0), at("tx", 0, 0, 0)));
  CommsRelay relay(p);
  relay.add(at("tx", 0, 0, 0), 0);
  relay.add(at("rx", 0, 80, 0), 0);
  EXPECT_EQ(routes(relay.relays(0)), (Routes{{"tx", "rx"}}));
}

// ---- staleness --------------------------------------------------------------------------------

TEST(CommsRelayStale, StaleReceiverGetsNothingAndIsListed) {
  // stale_time 5: rx last heard at 0, tx reports at 6 from 10 m (inside critical_range too).
  CommsRelay relay;
  relay.add(at("rx", 0, 10, 0), 0);
  relay.relays(0);
  relay.add(at("tx", 6, 0, 0), 6);
  EXPECT_TRUE(relay.relays(6).empty());
  EXPECT_EQ(relay.stale(6), (std::vector<std::string>{"rx"}));
  // Exactly stale_time old is not yet stale (MOOS: age > stale_time).
  EXPECT_TRUE(relay.stale(5).empty());
  // rx reports again: it is fresh, and its report reaches tx.
  relay.add(at("rx", 7, 10, 0), 7);
  EXPECT_TRUE(relay.stale(7).empty());
  EXPECT_EQ(routes(relay.relays(7)), (Routes{{"tx", "rx"}}));
}

TEST(CommsRelayStale, JudgedByReceiptTimeNotReportTime) {
  // rx's clock is 100 s behind, but it was received just now: not stale.
  CommsRelay relay;
  relay.add(at("rx", -100, 10, 0), 50);
  relay.add(at("tx", 50, 0, 0), 50);
  EXPECT_TRUE(relay.stale(51).empty());
  EXPECT_EQ(routes(relay.relays(51)), (Routes{{"tx", "rx"}, {"rx", "tx"}}));
}

TEST(CommsRelayStale, NegativeStaleTimeIsNeverStale) {
  CommsParams p;
  p.stale_time = -1;
  CommsRelay relay(p);
  relay.add(at("rx", 0, 50, 0), 0);
  relay.relays(0);
  relay.add(at("tx", 1e6, 0, 0), 1e6);
  EXPECT_TRUE(relay.stale(1e6).empty());
  EXPECT_EQ(routes(relay.relays(1e6)), (Routes{{"rx", "tx"}}));
}

TEST(CommsRelayStale, ForgottenAfterTwentyStaleTimes) {
  // stale_time 5: stale after 5 s, forgotten after 100 s (no longer listed, no longer a receiver).
  CommsRelay relay;
  relay.add(at("gone", 0, 10, 0), 0);
  EXPECT_EQ(relay.stale(100), (std::vector<std::string>{"gone"}));
  EXPECT_TRUE(relay.stale(100.5).empty());
  relay.add(at("tx", 101, 0, 0), 101);
  EXPECT_TRUE(relay.relays(101).empty());
  // Back after being forgotten: known again, at any report time.
  EXPECT_TRUE(relay.add(at("gone", 0.5, 10, 0), 102));
  EXPECT_EQ(routes(relay.relays(102)), (Routes{{"tx", "gone"}}));
}

// ---- which reports are relayed ----------------------------------------------------------------

TEST(CommsRelayReports, OwnReportIsNeverRelayed) {
  CommsRelay relay;
  relay.add(at("solo", 0, 0, 0), 0);
  EXPECT_TRUE(relay.relays(0).empty());
}

TEST(CommsRelayReports, OnlyNewReportsAreRelayed) {
  CommsRelay relay;
  relay.add(at("a", 0, 0, 0), 0);
  relay.add(at("b", 0, 20, 0), 0);
  EXPECT_EQ(routes(relay.relays(0)), (Routes{{"b", "a"}, {"a", "b"}}));
  EXPECT_TRUE(relay.relays(0.5).empty());  // nothing new
  relay.add(at("b", 1, 21, 0), 1);
  EXPECT_EQ(routes(relay.relays(1)), (Routes{{"a", "b"}}));
}

TEST(CommsRelayReports, OnlyTheLatestReportPerRound) {
  CommsRelay relay;
  relay.add(at("rx", 0, 0, 0), 0);
  relay.relays(0);
  relay.add(at("tx", 0.5, 10, 0), 0.5);
  relay.add(at("tx", 1.0, 12, 0), 1.0);
  const auto out = relay.relays(1.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].first, "rx");
  EXPECT_EQ(out[0].second.t, 1.0);
  EXPECT_EQ(out[0].second.x, 12);
}

TEST(CommsRelayReports, RelayedReportIsTheSendersAsGiven) {
  CommsRelay relay;
  relay.add(at("rx", 0, 0, 0), 0);
  const Report tx{"tx", "blue", 3.25, 11, -7, 123.5, 4.2};
  relay.add(tx, 3.3);
  const auto out = relay.relays(3.3);
  ASSERT_EQ(out.size(), 2u);  // tx -> rx, and rx's unrelayed first report -> tx
  EXPECT_EQ(out[1].first, "rx");
  const Report& got = out[1].second;
  EXPECT_EQ(got.name, tx.name);
  EXPECT_EQ(got.group, tx.group);
  EXPECT_EQ(got.t, tx.t);
  EXPECT_EQ(got.x, tx.x);
  EXPECT_EQ(got.y, tx.y);
  EXPECT_EQ(got.heading, tx.heading);
  EXPECT_EQ(got.speed, tx.speed);
}

TEST(CommsRelayReports, OrderedBySenderThenReceiver) {
  CommsRelay relay;
  for (const char* n : {"deb", "abe", "cal", "ben"}) relay.add(at(n, 0, 0, 0), 0);
  EXPECT_EQ(routes(relay.relays(0)), (Routes{{"ben", "abe"},
                                             {"cal", "abe"},
                                             {"deb", "abe"},
                                             {"abe", "ben"},
                                             {"cal", "ben"},
                                             {"deb", "ben"},
                                             {"abe", "cal"},
                                             {"ben", "cal"},
                                             {"deb", "cal"},
                                             {"abe", "deb"},
                                             {"ben", "deb"},
                                             {"cal", "deb"}}));
}

TEST(CommsRelayReports, OlderOrDuplicateReportIsIgnored) {
  CommsRelay relay;
  relay.add(at("rx", 0, 0, 0), 0);
  relay.relays(0);
  EXPECT_TRUE(relay.add(at("tx", 3, 10, 0), 3));
  EXPECT_FALSE(relay.add(at("tx", 3, 500, 0), 3.1));  // same time
  EXPECT_FALSE(relay.add(at("tx", 2, 500, 0), 3.2));  // late arrival
  const auto out = relay.relays(3.2);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].second.x, 10);
}

TEST(CommsRelayReports, MinReportInterval) {
  // min_rpt_interval 2 s per (sender, receiver) beyond critical_range; inside it, always.
  CommsParams p;
  p.min_rpt_interval = 2;
  CommsRelay relay(p);
  relay.add(at("far", 0, 50, 0), 0);
  relay.add(at("near", 0, 10, 0), 0);
  relay.relays(0);
  std::vector<Routes> got;
  for (double t : {1.0, 1.5, 2.0, 2.5, 3.0}) {
    relay.add(at("far", t, 50, 0), t);
    relay.add(at("near", t, 10, 0), t);
    relay.add(at("tx", t, 0, 0), t);
    Routes from_tx;
    for (const auto& route : routes(relay.relays(t))) {
      if (route.second == "tx") from_tx.push_back(route);
    }
    got.push_back(from_tx);
  }
  // tx -> far at 1.0, then 3.0 (>= 2 s later); tx -> near every round.
  const Routes both{{"far", "tx"}, {"near", "tx"}};
  const Routes near_only{{"near", "tx"}};
  EXPECT_EQ(got, (std::vector<Routes>{both, near_only, near_only, near_only, both}));
}

TEST(CommsRelayReports, SetParamsAppliesAtTheNextRound) {
  CommsRelay relay;
  relay.add(at("rx", 0, 200, 0), 0);
  relay.relays(0);
  relay.add(at("tx", 1, 0, 0), 1);
  CommsParams p;
  p.comms_range = 250;  // UNC_COMMS_RANGE
  relay.set_params(p);
  EXPECT_EQ(routes(relay.relays(1)), (Routes{{"rx", "tx"}}));
  p.critical_range = -1;
  EXPECT_THROW(relay.set_params(p), std::invalid_argument);
  EXPECT_EQ(relay.params().critical_range, 30);  // unchanged after the rejected update
}

// ---- bad input --------------------------------------------------------------------------------

TEST(CommsRelayInput, BadReportThrows) {
  CommsRelay relay;
  EXPECT_THROW(relay.add(at("", 0, 0, 0), 0), std::invalid_argument);
  EXPECT_THROW(relay.add(at("a", 0, std::nan(""), 0), 0), std::invalid_argument);
  EXPECT_THROW(relay.add(at("a", 0, 0, 0), std::nan("")), std::invalid_argument);
  EXPECT_TRUE(relay.relays(0).empty());
  EXPECT_TRUE(relay.stale(100).empty());  // nothing was recorded
}

struct BadCommsCase {
  const char* name;
  CommsParams p;
  const char* field;
};

class CommsParamsValidate : public ::testing::TestWithParam<BadCommsCase> {};

TEST_P(CommsParamsValidate, RejectsWithTheFieldName) {
  const auto& c = GetParam();
  testing_support::expect_invalid_naming([&] { validate(c.p); }, c.field);
  EXPECT_THROW(CommsRelay{c.p}, std::invalid_argument);
}

CommsParams with(void (*edit)(CommsParams&)) {
  CommsParams p;
  edit(p);
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, CommsParamsValidate,
    ::testing::Values(
        BadCommsCase{"NaNCommsRange", with([](CommsParams& p) { p.comms_range = std::nan(""); }), "comms_range"},
        BadCommsCase{"NegativeCritical", with([](CommsParams& p) { p.critical_range = -1; }), "critical_range"},
        BadCommsCase{"InfiniteStale", with([](CommsParams& p) { p.stale_time = INFINITY; }), "stale_time"},
        BadCommsCase{"NaNInterval", with([](CommsParams& p) { p.min_rpt_interval = std::nan(""); }),
                     "min_rpt_interval"},
        BadCommsCase{"StealthTooLow", with([](CommsParams& p) { p.stealth = {{"a", 0.05}}; }), "stealth[a]"},
        BadCommsCase{"StealthTooHigh", with([](CommsParams& p) { p.stealth = {{"a", 1.5}}; }), "stealth[a]"},
        BadCommsCase{"EarangeTooLow", with([](CommsParams& p) { p.earange = {{"b", 0.5}}; }), "earange[b]"},
        BadCommsCase{"EarangeTooHigh", with([](CommsParams& p) { p.earange = {{"b", 11}}; }), "earange[b]"},
        BadCommsCase{"EmptyStealthName", with([](CommsParams& p) { p.stealth = {{"", 0.5}}; }), "stealth"}),
    [](const auto& tp) { return std::string(tp.param.name); });

TEST(CommsParamsValidate, DefaultsAndLimitsAreValid) {
  EXPECT_NO_THROW(validate(CommsParams{}));
  CommsParams p;
  p.comms_range = INFINITY;
  p.stealth = {{"a", 0.1}, {"b", 1}};
  p.earange = {{"a", 1}, {"b", 10}};
  p.stale_time = -1;
  EXPECT_NO_THROW(validate(p));
}

}  // namespace
}  // namespace forehand::comms
