#pragma once
// forehand-shore-bridge (pShare / uFldShoreBroker): the shoreside group's link to every vessel.
// Vessel reports, acknowledgements and status arrive as NODE_REPORT, COMMAND_ACK and APPCAST on
// the shoreside bus; COMMAND goes out to its target; NODE_REPORT_RELAY goes to the vessels it names.

#include <fhmsg/relayed_report_t.hpp>

#include "app/app.hpp"
#include "mission/fields.hpp"

#include <map>

namespace forehand::shoreside {

struct ShoreBridgeConfig {
  double rate = 10;  // Hz
};

template <class V>
void visit(V& v, ShoreBridgeConfig& c) {
  v("rate", c.rate, "iterations per mission second", mission::Limits{0, 1000, true, false});
}

class ShoreBridgeApp : public app::App {
 public:
  ShoreBridgeApp(const mission::Mission& m, ShoreBridgeConfig config);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return config_.rate; }
  std::string kind() const override { return "shore-bridge"; }
  void report(app::Report& out) const override;
  bool needs_fleet_link() const override { return true; }
  void set_fleet_link(app::FleetLink* link) override { link_ = link; }

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  void send(const std::string& to, const std::string& channel, app::Lane lane, std::vector<uint8_t> payload);
  void relay(const fhmsg::relayed_report_t& r);

  ShoreBridgeConfig config_;
  std::string mission_id_;
  std::string mission_text_;
  app::FleetLink* link_ = nullptr;
  bool announced_ = false;
  std::map<std::string, int64_t> from_vessel_;
  int64_t out_ = 0;
};

}  // namespace forehand::shoreside
