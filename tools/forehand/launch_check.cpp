#include "tools/forehand/launch_check.hpp"

#include <fhmsg/appcast_t.hpp>
#include <fhmsg/command_t.hpp>
#include <lcm/lcm-cpp.hpp>
#include <poll.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "dds/dds_fleet_link.hpp"
#include "mission/mission_digest.hpp"
#include "tools/launcher/isolation.hpp"

namespace forehand::cli {

namespace {

bool decode_app(const void* data, int size, tools::HeardApp& out) {
  fhmsg::appcast_t a;
  if (a.decode(data, 0, size) != size) return false;
  out = {a.node, a.app, a.mission_id, a.mission_digest, a.source};
  return true;
}

// Counts everything one bus carries; APPCASTs also say who sent them.
struct BusEar {
  explicit BusEar(tools::HeardBus& h) : heard(h) {}
  tools::HeardBus& heard;
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    ++heard.channels[channel];
    tools::HeardApp a;
    if (channel == "APPCAST" && decode_app(rbuf->data, static_cast<int>(rbuf->data_size), a)) heard.apps.insert(a);
    fhmsg::command_t c;
    const int size = static_cast<int>(rbuf->data_size);
    if (channel == "COMMAND" && c.decode(rbuf->data, 0, size) == size) ++heard.command_ids[c.mission_id];
  }
};

}  // namespace

std::vector<std::string> check_isolation(const mission::Mission& m, const std::vector<std::string>& starts, double seconds) {
  tools::LaunchPlan plan{m.id, mission::mission_digest(m), starts, {"shoreside"}};
  for (const auto& v : m.vessels) plan.mission_groups.push_back(v.name);

  std::vector<tools::HeardBus> buses;
  buses.reserve(starts.size());
  for (const auto& g : starts) {
    const mission::VesselSpec* v = m.find(g);
    buses.push_back({g, mission::udpm_url(m, v ? v->port : m.shoreside_port), {}, {}, {}});
  }
  std::vector<std::unique_ptr<lcm::LCM>> lcms;
  std::vector<std::unique_ptr<BusEar>> ears;
  for (auto& b : buses) {
    auto l = std::make_unique<lcm::LCM>(b.url);
    if (!l->good()) throw std::runtime_error("cannot open LCM bus " + b.url + " to check it is free");
    ears.push_back(std::make_unique<BusEar>(b));
    l->subscribe(".*", &BusEar::on_message, ears.back().get());
    lcms.push_back(std::move(l));
  }
  tools::HeardPartition partition;
  partition.where = "DDS domain " + std::to_string(m.dds_domain) + ", partition '" + m.id + "'";
  std::unique_ptr<app::FleetLink> monitor;
  try {
    monitor = dds::make_monitor(m);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot listen on ") + partition.where + ": " + e.what());
  }

  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    std::vector<pollfd> fds;
    for (auto& l : lcms) fds.push_back({l->getFileno(), POLLIN, 0});
    if (::poll(fds.data(), fds.size(), 20) > 0) {
      for (size_t i = 0; i < fds.size(); ++i)
        if (fds[i].revents & POLLIN) lcms[i]->handleTimeout(0);
    }
    for (const auto& e : monitor->receive()) {
      partition.origins.insert(e.origin);
      tools::HeardApp a;
      if (e.channel == "APPCAST" && decode_app(e.payload.data(), static_cast<int>(e.payload.size()), a)) partition.apps.insert(a);
      if (e.channel == "MISSION") partition.shoreside_digests.insert(mission::text_digest(std::string(e.payload.begin(), e.payload.end())));
    }
  }
  return tools::isolation_problems(plan, buses, partition);
}

}  // namespace forehand::cli
