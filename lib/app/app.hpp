#pragma once
// The one app model (ARCHITECTURE.md section 3). An app is configured from the mission file,
// subscribes to channels on its bus, gets messages through typed handlers, iterates at its own
// rate with the mission time passed in, and describes itself in a status report (appcast).
// It never reads a clock and never opens a socket: a host does both.

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "app/bus.hpp"
#include "app/fleet_link.hpp"
#include "mission/mission.hpp"

namespace forehand::app {

/// What an app reports about itself (MOOS AppCast): free lines and warnings.
struct Report {
  std::vector<std::string> lines;
  std::vector<std::string> warnings;
};

class App {
 public:
  virtual ~App() = default;

  /// Subscribes the app's channels; the bus is kept for publishing. Called once by the host.
  void attach(Bus& bus) {
    bus_ = &bus;
    on_attach(bus);
  }
  /// One iteration at mission time `now` (seconds), called at rate_hz().
  virtual void iterate(double now) = 0;
  virtual double rate_hz() const = 0;
  /// The app's kind, e.g. "sim"; with node() it names the app in logs and status.
  virtual std::string kind() const = 0;
  virtual void report(Report& out) const = 0;
  /// Called once when the host stops, at mission time `now`.
  virtual void finish(double /*now*/) {}
  /// Bridges only: true when the app needs a link to the other process groups, which the host
  /// then provides with set_fleet_link() before attach().
  virtual bool needs_fleet_link() const { return false; }
  virtual void set_fleet_link(FleetLink* /*link*/) {}

  /// Restart into a run under way (process host, `--run-dir`): before the first iteration the
  /// host hands the app every message its community's log holds on these channels, in log
  /// order, through resume(), so it goes on where the process it replaces stopped (the
  /// collision detector: its running totals, from its own ENCOUNTER events).
  virtual std::vector<std::string> resume_channels() const { return {}; }
  /// One logged message of a resume channel; returns false when it cannot be decoded.
  virtual bool resume(const std::string& /*channel*/, const uint8_t* /*data*/, int /*size*/) { return true; }

  const std::string& node() const { return node_; }

 protected:
  explicit App(std::string node) : node_(std::move(node)) {}
  virtual void on_attach(Bus& bus) = 0;
  Bus& bus() { return *bus_; }
  const Bus& bus() const { return *bus_; }

 private:
  std::string node_;
  Bus* bus_ = nullptr;
};

/// A channel an app uses, for --interface.
struct ChannelUse {
  std::string channel;
  std::string type;     // lcm type, e.g. "fhmsg.nav_t"
  std::string meaning;
  std::string sample;   // a sample value, as text
};

/// Everything a host or the CLI needs to know about an app kind.
struct AppInfo {
  std::string kind;        // "sim"
  std::string moos_name;   // the MOOS-IvP app it mirrors, e.g. "uSimMarine"
  std::string synopsis;
  std::vector<ChannelUse> subscribes;
  std::vector<ChannelUse> publishes;
  /// Prints a valid vessel block for this app (used by --example).
  std::function<void(std::ostream&)> example;
  /// Builds the app for one vessel of a mission (for shoreside apps, shoreside_spec(m));
  /// throws mission::ConfigError on a bad block.
  std::function<std::unique_ptr<App>(const mission::Mission&, const mission::VesselSpec&)> make;
  /// True for the shoreside group's apps: they serve the community "shoreside", not a vessel.
  bool shoreside = false;
};

}  // namespace forehand::app
