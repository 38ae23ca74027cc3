#include "host/inprocess_host.hpp"

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/desired_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/app.hpp"
#include "clock/clock.hpp"
#include "unit/support/bus_watch.hpp"

namespace forehand::host {
namespace {

namespace fs = std::filesystem;

// Publishes a tick (desired_t, utime = its iteration time) on `out` every iteration and
// records every tick it receives on `in`, with the host time of delivery.
class TickApp : public app::App {
 public:
  struct Received {
    int64_t sent_utime;
    int64_t delivered_utime;
  };

  TickApp(std::string node, std::string kind, double rate, std::string out, std::string in)
      : App(std::move(node)), kind_(std::move(kind)), rate_(rate), out_(std::move(out)), in_(std::move(in)) {}

  void iterate(double now) override {
    iterations.push_back(clock::to_utime(now));
    received_at_iteration.push_back(received.size());
    fhmsg::desired_t d;
    d.utime = clock::to_utime(now);
    d.heading = static_cast<double>(iterations.size());
    d.speed = rate_;
    d.allstop = false;
    bus().publish(out_, d);
  }
  double rate_hz() const override { return rate_; }
  std::string kind() const override { return kind_; }
  void report(app::Report& out) const override {
    out.lines.push_back(kind_ + ": " + std::to_string(iterations.size()) + " iterations");
  }
  void finish(double now) override { finished_at = now; }

  int64_t garbled() const { return bus().garbled(); }
  int64_t messages_in() const { return bus().messages_in(); }

  std::vector<int64_t> iterations;                // utime of each iteration
  std::vector<size_t> received_at_iteration;      // received.size() when each iteration started
  std::vector<Received> received;
  double finished_at = -1;

 protected:
  void on_attach(app::Bus& bus) override {
    bus.subscribe<fhmsg::desired_t>(in_, [this](const fhmsg::desired_t& d) {
      received.push_back({d.utime, clock::to_utime(this->bus().now())});
    });
  }

 private:
  std::string kind_;
  double rate_;
  std::string out_, in_;
};

// Forwards every message on `in` to `out` from inside the handler, through its Bus.
class RelayApp : public app::App {
 public:
  RelayApp(std::string node, std::string in, std::string out) : App(std::move(node)), in_(std::move(in)), out_(std::move(out)) {}
  void iterate(double) override {}
  double rate_hz() const override { return 1; }
  std::string kind() const override { return "relay"; }
  void report(app::Report&) const override {}

 protected:
  void on_attach(app::Bus& bus) override {
    bus.subscribe<fhmsg::desired_t>(in_, [this](const fhmsg::desired_t& d) { this->bus().publish(out_, d); });
  }

 private:
  std::string in_, out_;
};

struct AppcastRecorder {
  std::vector<fhmsg::appcast_t> casts;
  void on_appcast(const lcm::ReceiveBuffer*, const std::string&, const fhmsg::appcast_t* m) { casts.push_back(*m); }
};

// fast (10 Hz) ticks on FAST and listens to SLOW; slow (4 Hz) the other way round.
struct TwoApps {
  InProcessHost host;
  TickApp* fast = nullptr;
  TickApp* slow = nullptr;

  TwoApps() {
    host.add_community("harbor");
    auto f = std::make_unique<TickApp>("henry", "fast", 10, "FAST", "SLOW");
    auto s = std::make_unique<TickApp>("henry", "slow", 4, "SLOW", "FAST");
    fast = f.get();
    slow = s.get();
    host.add_app("harbor", std::move(f));
    host.add_app("harbor", std::move(s));
  }
};

// A fresh, empty directory under the test temp dir, removed again on destruction.
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::path(::testing::TempDir()) /
           ("forehand_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name() + "_" + name);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(InProcessHostClock, StepIsTheGcdOfAppPeriodsAndAppcastPeriod) {
  TwoApps t;
  t.host.run(0);
  EXPECT_EQ(t.host.step_us(), 50'000);  // gcd(100 ms, 250 ms, 1 s)
}

TEST(InProcessHostClock, AppcastPeriodEntersTheGcd) {
  // 0.75 s alone would step at 750 ms; with the 1 s appcast period the step is 250 ms.
  InProcessHost host;
  host.add_community("harbor");
  host.add_app("harbor", std::make_unique<TickApp>("henry", "slowest", 1.0 / 0.75, "A", "B"));
  host.run(0);
  EXPECT_EQ(host.step_us(), 250'000);
}

TEST(InProcessHostClock, PeriodsAreRoundedToWholeMilliseconds) {
  // 3 Hz is 333333.3 us: unrounded, the gcd with the 1 s appcast period would be a 1 us step.
  InProcessHost host;
  host.add_community("harbor");
  host.add_app("harbor", std::make_unique<TickApp>("henry", "third", 3, "A", "B"));
  host.run(0);
  EXPECT_EQ(host.step_us(), 1'000);  // gcd(333 ms, 1 s)
}

TEST(InProcessHostClock, SingleAppStepsAtItsOwnPeriodWhenItDividesOneSecond) {
  InProcessHost host;
  host.add_community("harbor");
  host.add_app("harbor", std::make_unique<TickApp>("henry", "quarter", 4, "A", "B"));
  host.run(0);
  EXPECT_EQ(host.step_us(), 250'000);
}

TEST(InProcessHostRun, IterationCountsOverTenSeconds) {
  TwoApps t;
  t.host.run(10.0);
  EXPECT_EQ(t.fast->iterations.size(), 101u);  // t = 0, 0.1, ..., 10
  EXPECT_EQ(t.slow->iterations.size(), 41u);   // t = 0, 0.25, ..., 10
  for (size_t i = 0; i < t.fast->iterations.size(); ++i) EXPECT_EQ(t.fast->iterations[i], static_cast<int64_t>(i) * 100'000);
  for (size_t i = 0; i < t.slow->iterations.size(); ++i) EXPECT_EQ(t.slow->iterations[i], static_cast<int64_t>(i) * 250'000);
  EXPECT_NEAR(t.host.now(), 10.05, 1e-9);  // stopped after the step at t = 10

  // Resuming continues where it stopped without repeating t = 10.
  t.host.run(11.0);
  EXPECT_EQ(t.fast->iterations.size(), 111u);
  EXPECT_EQ(t.slow->iterations.size(), 45u);

  t.host.finish();
  EXPECT_NEAR(t.fast->finished_at, 11.05, 1e-9);
  EXPECT_NEAR(t.slow->finished_at, 11.05, 1e-9);
}

TEST(InProcessHostRun, MessagesArriveInTheStepTheyWerePublished) {
  TwoApps t;
  t.host.run(10.0);
  // Every tick is delivered, at the mission time it was sent: before the clock advances.
  ASSERT_EQ(t.slow->received.size(), t.fast->iterations.size());
  ASSERT_EQ(t.fast->received.size(), t.slow->iterations.size());
  for (const auto* app : {t.fast, t.slow}) {
    for (const auto& r : app->received) EXPECT_EQ(r.delivered_utime, r.sent_utime) << app->kind();
  }
  // So each iteration has seen every tick of the earlier steps, and none of its own step
  // (fast iterates before slow within a step, but delivery waits for the end of the step).
  for (size_t i = 0; i < t.slow->iterations.size(); ++i) {
    const int64_t now = t.slow->iterations[i];
    size_t earlier = 0;
    for (int64_t sent : t.fast->iterations) earlier += sent < now ? 1 : 0;
    EXPECT_EQ(t.slow->received_at_iteration[i], earlier) << "slow at " << now;
  }
  for (size_t i = 0; i < t.fast->iterations.size(); ++i) {
    const int64_t now = t.fast->iterations[i];
    size_t earlier = 0;
    for (int64_t sent : t.slow->iterations) earlier += sent < now ? 1 : 0;
    EXPECT_EQ(t.fast->received_at_iteration[i], earlier) << "fast at " << now;
  }
}

TEST(InProcessHostRun, MessagesPublishedByHandlersArriveInTheSameStep) {
  // FAST goes to the relay, which answers on ECHO while it is being delivered: the answer is
  // delivered in the same step too, after the message that caused it.
  InProcessHost host;
  host.add_community("harbor");
  auto f = std::make_unique<TickApp>("henry", "fast", 10, "FAST", "ECHO");
  TickApp* fast = f.get();
  host.add_app("harbor", std::move(f));
  host.add_app("harbor", std::make_unique<RelayApp>("henry", "FAST", "ECHO"));
  host.run(3.0);
  ASSERT_EQ(fast->received.size(), fast->iterations.size());
  for (const auto& r : fast->received) EXPECT_EQ(r.delivered_utime, r.sent_utime);
  for (size_t i = 0; i < fast->iterations.size(); ++i) EXPECT_EQ(fast->received_at_iteration[i], i);
}

TEST(InProcessHostRun, MessagesNobodyListensToDoNotStallDelivery) {
  // Without logs nobody subscribes to FAST or SLOW here but the apps: a bus that dropped such
  // messages would leave the host waiting for messages that never come.
  InProcessHost host;
  host.add_community("harbor");
  auto f = std::make_unique<TickApp>("henry", "fast", 10, "FAST", "NOBODY_SENDS_THIS");
  TickApp* fast = f.get();
  host.add_app("harbor", std::move(f));
  host.add_app("harbor", std::make_unique<TickApp>("henry", "slow", 4, "NOBODY_LISTENS", "FAST"));
  host.run(2.0);
  host.finish();
  EXPECT_EQ(fast->iterations.size(), 21u);
  EXPECT_TRUE(fast->received.empty());
}

TEST(InProcessHostRun, APublishOnTheBusBeforeARunIsDeliveredInItsFirstStep) {
  TwoApps t;
  t.host.run(1.0);
  const size_t before = t.fast->received.size();
  fhmsg::desired_t d{};
  d.utime = 123;
  t.host.bus("harbor").publish("SLOW", d);  // on the test's own Bus, not an app's
  t.host.run(1.2);
  ASSERT_GT(t.fast->received.size(), before);
  EXPECT_EQ(t.fast->received[before].sent_utime, 123);
  EXPECT_EQ(t.fast->received[before].delivered_utime, 1'050'000);  // the first step of the second run
}

TEST(InProcessHostRun, OneAppcastPerSecondPerApp) {
  TwoApps t;
  AppcastRecorder rec;
  test_support::watch(t.host.bus("harbor"), "APPCAST", &AppcastRecorder::on_appcast, &rec);
  t.host.run(10.0);
  std::map<std::string, std::vector<int64_t>> times;
  for (const auto& c : rec.casts) times[c.app].push_back(c.utime);
  ASSERT_EQ(times.size(), 2u);
  for (const auto& [app, ts] : times) {
    ASSERT_EQ(ts.size(), 10u) << app;  // t = 1 .. 10, none at t = 0
    for (size_t i = 0; i < ts.size(); ++i) EXPECT_EQ(ts[i], static_cast<int64_t>(i + 1) * 1'000'000) << app;
  }
  const fhmsg::appcast_t& last = rec.casts.back();
  EXPECT_EQ(last.app, "slow");
  EXPECT_EQ(last.node, "henry");
  EXPECT_EQ(last.community, "harbor");
  EXPECT_DOUBLE_EQ(last.rate_hz, 4);
  EXPECT_DOUBLE_EQ(last.measured_hz, 4);
  EXPECT_EQ(last.iterations, 41);
  EXPECT_EQ(last.garbled, 0);
  ASSERT_EQ(last.num_lines, 1);
  EXPECT_EQ(last.lines[0], "slow: 41 iterations");
  EXPECT_EQ(last.num_warnings, 0);
}

TEST(InProcessHostRun, AppcastPeriodIsConfigurable) {
  TwoApps t;
  t.host.set_appcast_period(10);
  AppcastRecorder rec;
  test_support::watch(t.host.bus("harbor"), "APPCAST", &AppcastRecorder::on_appcast, &rec);
  t.host.run(25.0);
  std::map<std::string, std::vector<int64_t>> times;
  for (const auto& c : rec.casts) times[c.app].push_back(c.utime);
  for (const auto& [app, ts] : times) EXPECT_EQ(ts, (std::vector<int64_t>{10'000'000, 20'000'000})) << app;
  EXPECT_THROW(t.host.set_appcast_period(5), std::logic_error) << "changed after run";
  InProcessHost fresh;
  EXPECT_THROW(fresh.set_appcast_period(0), std::invalid_argument);
  EXPECT_THROW(fresh.set_appcast_period(0.0004), std::invalid_argument);
}

TEST(InProcessHostRun, GarbledBytesAreCountedAndDropped) {
  TwoApps t;
  AppcastRecorder rec;
  test_support::watch(t.host.bus("harbor"), "APPCAST", &AppcastRecorder::on_appcast, &rec);
  t.host.run(0.5);
  const size_t typed_before = t.slow->received.size();
  const int64_t in_before = t.slow->messages_in();
  EXPECT_EQ(t.slow->garbled(), 0);

  const std::string junk = "this is not an LCM message";
  t.host.bus("harbor").publish_raw("FAST", std::vector<uint8_t>(junk.begin(), junk.end()));
  t.host.bus("harbor").publish_raw("FAST", std::vector<uint8_t>(junk.begin(), junk.begin() + 3));
  t.host.drain();
  EXPECT_EQ(t.slow->garbled(), 2);
  EXPECT_EQ(t.slow->messages_in(), in_before + 2);
  EXPECT_EQ(t.slow->received.size(), typed_before);  // the typed handler never saw them
  EXPECT_EQ(t.fast->garbled(), 0);                     // fast does not listen to FAST

  // Real ticks still get through, and the status report names the channel.
  t.host.run(1.0);
  EXPECT_GT(t.slow->received.size(), typed_before);
  EXPECT_EQ(t.slow->garbled(), 2);
  ASSERT_FALSE(rec.casts.empty());
  const fhmsg::appcast_t* slow_cast = nullptr;
  for (const auto& c : rec.casts)
    if (c.app == "slow") slow_cast = &c;
  ASSERT_NE(slow_cast, nullptr);
  EXPECT_EQ(slow_cast->garbled, 2);
  ASSERT_EQ(slow_cast->num_warnings, 1);
  EXPECT_EQ(slow_cast->warnings[0], "2 garbled message(s) dropped on FAST");
}

TEST(InProcessHostRun, SameRunTwiceGivesIdenticalLogs) {
  ScratchDir a("a"), b("b");
  for (const fs::path& dir : {a.path, b.path}) {
    TwoApps t;
    t.host.record_logs(dir);
    t.host.run(10.0);
    t.host.finish();
  }
  const fs::path log_a = a.path / "harbor.lcmlog";
  const fs::path log_b = b.path / "harbor.lcmlog";
  ASSERT_TRUE(fs::exists(log_a));
  ASSERT_TRUE(fs::exists(log_b));
  const std::string bytes_a = read_bytes(log_a);
  const std::string bytes_b = read_bytes(log_b);
  // 101 + 41 ticks and 20 appcasts, each with a header: far from empty.
  EXPECT_GT(bytes_a.size(), 162u * 40u);
  EXPECT_TRUE(bytes_a == bytes_b) << "logs differ: " << bytes_a.size() << " vs " << bytes_b.size() << " bytes";

  // Log timestamps are mission time, not wall time.
  lcm::LogFile log(log_a.string(), "r");
  ASSERT_TRUE(log.good());
  int64_t events = 0, last = -1;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    EXPECT_GE(ev->timestamp, last);
    EXPECT_LE(ev->timestamp, 10'000'000);
    last = ev->timestamp;
    ++events;
  }
  EXPECT_EQ(events, 101 + 41 + 20);
  EXPECT_EQ(last, 10'000'000);
}

TEST(InProcessHostSetup, RejectsDuplicateAndUnknownCommunities) {
  InProcessHost host;
  host.add_community("harbor");
  EXPECT_THROW(host.add_community("harbor"), std::invalid_argument);
  EXPECT_THROW(host.bus("lake"), std::invalid_argument);
  EXPECT_THROW(host.add_app("lake", std::make_unique<TickApp>("henry", "fast", 10, "A", "B")), std::invalid_argument);
  EXPECT_THROW(host.add_app("harbor", std::make_unique<TickApp>("henry", "stopped", 0, "A", "B")), std::invalid_argument);
  host.add_app("harbor", std::make_unique<TickApp>("henry", "fast", 10, "A", "B"));
  ASSERT_EQ(host.apps().size(), 1u);
  host.run(0);
  EXPECT_THROW(host.add_app("harbor", std::make_unique<TickApp>("henry", "late", 10, "A", "B")), std::logic_error);
}

}  // namespace
}  // namespace forehand::host
