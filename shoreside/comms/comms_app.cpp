#include "shoreside/comms/comms_app.hpp"

#include <fhmsg/relayed_report_t.hpp>

#include <sstream>

#include "clock/clock.hpp"
#include "mission/yaml_fields.hpp"
#include "shoreside/fleet_report.hpp"

namespace forehand::shoreside {

CommsApp::CommsApp(CommsConfig config) : App("shoreside"), config_(config), relay_(config.params) {}

void CommsApp::on_attach(app::Bus& bus) {
  bus.subscribe<fhmsg::node_report_t>("NODE_REPORT", [this](const fhmsg::node_report_t& r) {
    try {
      if (relay_.add(to_fleet_report(r), this->bus().now())) latest_[r.name] = r;
    } catch (const std::invalid_argument&) {
      ++rejected_;  // a report with no name or non-finite fields: counted, never relayed
    }
  });
}

void CommsApp::iterate(double now) {
  // relays() orders its pairs by sender, so each sender's receivers are one run: one message.
  const auto relays = relay_.relays(now);
  for (size_t i = 0; i < relays.size();) {
    const std::string& from = relays[i].second.name;
    fhmsg::relayed_report_t m;
    m.utime = clock::to_utime(now);
    m.report = latest_[from];
    for (; i < relays.size() && relays[i].second.name == from; ++i) {
      m.to.push_back(relays[i].first);
      ++relayed_to_[relays[i].first];
    }
    m.num_to = static_cast<int32_t>(m.to.size());
    bus().publish("NODE_REPORT_RELAY", m);
  }
  stale_ = relay_.stale(now);
}

void CommsApp::report(app::Report& out) const {
  std::ostringstream os;
  os << "comms_range " << config_.params.comms_range << " m, critical_range " << config_.params.critical_range
     << " m, vessels heard: " << latest_.size();
  out.lines.push_back(os.str());
  for (const auto& [to, n] : relayed_to_) out.lines.push_back("  relayed to " + to + ": " + std::to_string(n));
  for (const auto& s : stale_) out.warnings.push_back("stale vessel: " + s);
  if (rejected_) out.warnings.push_back(std::to_string(rejected_) + " invalid node report(s) rejected");
}

CommsConfig comms_config(const mission::Mission& m) {
  return mission::read_checked_block(mission::shoreside_block(m, "comms"), m.file, "shoreside.comms", CommsConfig{},
                                     [](const CommsConfig& c) { comms::validate(c.params); }, "see forehand-comms --example");
}

const app::AppInfo& CommsApp::info() {
  static const app::AppInfo i{
      "comms",
      "uFldNodeComms",
      "range-limited relay of node reports between vessels",
      {{"NODE_REPORT", "fhmsg.node_report_t", "every vessel's node report", "name=abe x=80 y=20 group=contacts"}},
      {{"NODE_REPORT_RELAY", "fhmsg.relayed_report_t", "one report and the vessels it goes to", "to=[ben,nelson] report.name=abe"}},
      [](std::ostream& os) {
        os << "shoreside:\n  comms:\n";
        mission::print_example(os, 4, CommsConfig{});
      },
      [](const mission::Mission& m, const mission::VesselSpec&) -> std::unique_ptr<app::App> {
        return std::make_unique<CommsApp>(comms_config(m));
      },
      true};
  return i;
}

}  // namespace forehand::shoreside
