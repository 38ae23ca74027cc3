#pragma once
// The in-process host: every app of a mission in one process, one LocalBus hub per community
// (app/local_bus.hpp; or LCM memq://, kept to measure against), a stepped clock. Deterministic: fixed step (the greatest common divisor of the
// app periods, each rounded to whole milliseconds), apps iterated in the order they were
// added, and every message published in a step delivered before the next step starts.

#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/app.hpp"
#include "clock/clock.hpp"
#include "host/appcast.hpp"
#include "host/memory_fleet_link.hpp"

namespace forehand::host {

/// What carries each community's messages: the LocalBus FIFO, or LCM's memq:// provider (the
/// bus before issue 18; logs are bit-identical either way, memq is slower).
enum class BusKind { local, memq };

/// "local" or "memq" to a BusKind; false for anything else.
bool parse_bus_kind(const std::string& text, BusKind& out);

class InProcessHost {
 public:
  explicit InProcessHost(BusKind kind = BusKind::local);
  ~InProcessHost();

  /// Adds a community (a bus). Names must be unique.
  void add_community(const std::string& name);
  /// Adds an app to a community; apps iterate in the order added.
  void add_app(const std::string& community, std::unique_ptr<app::App> a);
  /// Records every message of every community to `<dir>/<community>.lcmlog`, stamped with
  /// mission time. Call before run().
  void record_logs(const std::filesystem::path& dir);
  /// Hands every message of every community, as its log records it (same fields, same order),
  /// to `tap` as it is delivered: a run is summarised live instead of reading its logs back.
  /// Call before run().
  using EventTap = std::function<void(const std::string& community, const lcm::LogEvent& ev)>;
  void tap_events(EventTap tap);

  /// Mission seconds between each app's APPCAST (default kAppcastPeriod, whole milliseconds,
  /// > 0). Batch runs use a longer period: nobody watches them live, and status text is costly.
  /// Call before run(); throws std::invalid_argument for a bad value.
  void set_appcast_period(double seconds);
  /// The mission every APPCAST names (source is always "inprocess", so runs stay bit-identical).
  void set_mission_identity(const std::string& mission_id, const std::string& mission_digest);

  /// Runs from the current time to mission time `until` (seconds). `progress` is called about
  /// once per simulated minute with the mission time.
  void run(double until, const std::function<void(double)>& progress = {});
  /// Calls finish() on every app; closes logs.
  void finish();

  double now() const { return clock_.now(); }
  int64_t step_us() const { return clock_.step_us; }
  /// A Bus of its own on a community, e.g. for a test to publish a command or watch a channel
  /// (its handlers come after every app's). Publish on it between runs, then call drain() (or the
  /// next run() delivers it in its first step).
  app::Bus& bus(const std::string& community);
  /// Delivers every queued message on every bus (also used by tests after publishing).
  void drain();
  std::vector<app::App*> apps() const;

 private:
  struct Community;
  struct Slot;
  Community& community(const std::string& name);
  void compute_step();
  // drain() without a select() per message: delivers exactly the messages the Buses counted.
  void deliver_pending();

  BusKind kind_;
  clock::SteppedClock clock_;
  MemoryFleetHub fleet_;
  std::vector<std::unique_ptr<Community>> communities_;
  std::vector<std::unique_ptr<Slot>> slots_;
  bool started_ = false;
  int64_t appcast_us_ = 0;  // 0 = kAppcastPeriod
  Sender sender_{"", "", "inprocess"};
  EventTap tap_;
};

}  // namespace forehand::host
