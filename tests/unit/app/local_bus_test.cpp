// LocalBus delivers as memq did: every message in publish order, to the hub's tap first and then
// to each handler of its channel in subscription order across all Buses; a message published by
// a handler queues behind the others; channels are literal names.
#include "app/local_bus.hpp"

#include <fhmsg/desired_t.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace forehand::app {
namespace {

fhmsg::desired_t desired(int64_t utime) {
  fhmsg::desired_t d{};
  d.utime = utime;
  return d;
}

TEST(LocalBus, PublishOrderTapFirstThenSubscriptionOrder) {
  LocalHub hub;
  std::vector<std::string> seen;
  hub.set_tap([&](const std::string& channel, const uint8_t*, int) { seen.push_back("tap:" + channel); });
  LocalBus a(hub, "c"), b(hub, "c");
  b.subscribe<fhmsg::desired_t>("X", [&](const fhmsg::desired_t& d) { seen.push_back("b:X" + std::to_string(d.utime)); });
  a.subscribe<fhmsg::desired_t>("X", [&](const fhmsg::desired_t& d) { seen.push_back("a:X" + std::to_string(d.utime)); });
  a.subscribe<fhmsg::desired_t>("Y", [&](const fhmsg::desired_t& d) { seen.push_back("a:Y" + std::to_string(d.utime)); });
  a.publish("X", desired(1));
  b.publish("Y", desired(2));
  a.publish("X", desired(3));
  EXPECT_EQ(hub.pending(), 3u);
  EXPECT_TRUE(seen.empty());  // nothing before delivery
  while (hub.deliver_one()) {
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"tap:X", "b:X1", "a:X1", "tap:Y", "a:Y2", "tap:X", "b:X3", "a:X3"}));
}

TEST(LocalBus, AMessagePublishedByAHandlerQueuesBehindTheRest) {
  LocalHub hub;
  LocalBus bus(hub, "c");
  std::vector<int64_t> order;
  bus.subscribe<fhmsg::desired_t>("PING", [&](const fhmsg::desired_t& d) {
    order.push_back(d.utime);
    if (d.utime < 100) bus.publish("PING", desired(d.utime + 100));  // an answer, published while delivering
  });
  bus.publish("PING", desired(1));
  bus.publish("PING", desired(2));
  while (hub.deliver_one()) {
  }
  EXPECT_EQ(order, (std::vector<int64_t>{1, 2, 101, 102}));
  EXPECT_EQ(hub.pending(), 0u);
}

TEST(LocalBus, LiteralChannelsGarbledCountsAndBigMessagesSurviveReuse) {
  LocalHub hub;
  LocalBus pub(hub, "c"), sub(hub, "c");
  int exact = 0, local = 0;
  sub.subscribe_raw("NODE_REPORT", [&](const uint8_t*, int) { ++exact; });
  sub.subscribe_raw("NODE_REPORT_LOCAL", [&](const uint8_t*, int) { ++local; });
  sub.subscribe<fhmsg::desired_t>("D", [](const fhmsg::desired_t&) {});
  pub.publish_raw("NODE_REPORT_LOCAL", {1});
  pub.publish_raw(".*", {1});  // a name, not a pattern: nobody listens to it
  pub.publish_raw("D", {9, 9, 9});
  // Larger than a store chunk, then many small ones: nothing is overwritten while queued.
  std::vector<uint8_t> big(3u << 20, 7);
  int big_size = 0;
  sub.subscribe_raw("BIG", [&](const uint8_t* d, int n) {
    big_size = n;
    EXPECT_EQ(d[n - 1], 7);
  });
  pub.publish_raw("BIG", big);
  for (int i = 0; i < 1000; ++i) pub.publish_raw("NODE_REPORT", std::vector<uint8_t>(100, static_cast<uint8_t>(i)));
  while (hub.deliver_one()) {
  }
  EXPECT_EQ(exact, 1000);
  EXPECT_EQ(local, 1);
  EXPECT_EQ(big_size, 3 << 20);
  EXPECT_EQ(sub.garbled(), 1);
  EXPECT_EQ(sub.garbled_by_channel().at("D"), 1);
  // Round two reuses the store.
  pub.publish_raw("BIG", big);
  while (hub.deliver_one()) {
  }
  EXPECT_EQ(big_size, 3 << 20);
}

}  // namespace
}  // namespace forehand::app
