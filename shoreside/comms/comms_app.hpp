#pragma once
// forehand-comms (uFldNodeComms): relays each vessel's node report only to the vessels within
// comms range (critical range always), as NODE_REPORT_RELAY for the shore bridge to deliver.
// Vessels learn of each other only through it.

#include <fhmsg/node_report_t.hpp>

#include <map>

#include "app/app.hpp"
#include "comms/comms_relay.hpp"
#include "mission/fields.hpp"

namespace forehand::shoreside {

struct CommsConfig {
  comms::CommsParams params;
  double rate = 2;  // Hz
};

template <class V>
void visit(V& v, CommsConfig& c) {
  using mission::Limits;
  v("rate", c.rate, "iterations per mission second", Limits{0, 100, true, false});
  v("comms_range", c.params.comms_range, "relay range, metres (< 0 = no limit)");
  v("critical_range", c.params.critical_range, "always relay inside this range, metres", Limits::at_least(0));
  v("stale_time", c.params.stale_time, "a vessel silent this long gets nothing, seconds (< 0 = never)");
  v("min_rpt_interval", c.params.min_rpt_interval, "least seconds between relays of one vessel (<= 0 = off)");
  v("groups", c.params.groups, "relay only within a vessel's own group");
}

/// shoreside.comms of `m`, checked (mission::ConfigError naming the key): what the app runs with,
/// and the range the viewer's pulses show.
CommsConfig comms_config(const mission::Mission& m);

class CommsApp : public app::App {
 public:
  CommsApp(CommsConfig config);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "comms"; }
  void report(app::Report& out) const override;

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  CommsConfig config_;
  comms::CommsRelay relay_;
  std::map<std::string, fhmsg::node_report_t> latest_;
  std::map<std::string, int64_t> relayed_to_;
  std::vector<std::string> stale_;
  int64_t rejected_ = 0;
};

}  // namespace forehand::shoreside
