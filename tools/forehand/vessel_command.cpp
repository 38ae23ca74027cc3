// forehand deploy|return|station|allstop: publishes COMMAND on the shoreside bus and waits for
// each addressed vessel's COMMAND_ACK coming back the same way.
#include <fhmsg/command_ack_t.hpp>
#include <fhmsg/command_t.hpp>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "host/cli_checks.hpp"
#include "host/process_host.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/mission_args.hpp"

namespace forehand::cli {

namespace {

struct CommandArgs {
  std::string mission;
  std::string vessel = "all";
  double timeout = 3.0;
};

struct AckCollector {
  std::string mission_id;
  int64_t sequence = 0;
  std::map<std::string, fhmsg::command_ack_t> acks;
  void on_ack(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    fhmsg::command_ack_t a;
    if (a.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) != static_cast<int>(rbuf->data_size)) return;
    if (a.mission_id == mission_id && a.sequence == sequence) acks[a.vessel] = a;
  }
};

int send(const std::string& verb, const CommandArgs& a) {
  auto m = load_checked(a.mission, std::nullopt, std::nullopt, std::nullopt);
  if (!m) return kUsage;
  std::vector<const mission::VesselSpec*> targets;
  for (const auto& v : m->vessels)
    if (a.vessel == "all" || v.name == a.vessel) targets.push_back(&v);
  if (targets.empty()) {
    std::cerr << "forehand " << verb << ": " << a.mission << ": no vessel named '" << a.vessel << "'; allowed: all";
    for (const auto& v : m->vessels) std::cerr << ", " << v.name;
    std::cerr << "\n";
    return kUsage;
  }
  AckCollector collector;
  collector.mission_id = m->id;
  collector.sequence = static_cast<int64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  // Commands go onto the shoreside bus; the shore bridge carries them over DDS to the vessels
  // and their acknowledgements back (the MOOS uFldShoreBroker path).
  const std::string url = mission::udpm_url(*m, m->shoreside_port);
  lcm::LCM bus(url);
  if (!bus.good()) {
    std::cerr << "forehand " << verb << ": " << host::udpm_failure_message(url) << "\n";
    return kFailed;
  }
  bus.subscribe("COMMAND_ACK", &AckCollector::on_ack, &collector);
  fhmsg::command_t c;
  c.utime = 0;
  c.mission_id = m->id;
  c.verb = verb;
  c.sequence = collector.sequence;
  c.sender = "forehand-cli-" + std::to_string(getpid());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.timeout);
  auto next_send = std::chrono::steady_clock::now();
  // Resend until acknowledged: a vessel still starting up, or a DDS link still discovering, is deaf.
  while (std::chrono::steady_clock::now() < deadline && collector.acks.size() < targets.size()) {
    if (std::chrono::steady_clock::now() >= next_send) {
      for (const auto* v : targets) {
        if (collector.acks.count(v->name)) continue;
        c.target = v->name;
        bus.publish("COMMAND", &c);
      }
      next_send += std::chrono::milliseconds(500);
    }
    bus.handleTimeout(10);
  }
  int missing = 0;
  for (const auto* v : targets) {
    auto it = collector.acks.find(v->name);
    if (it == collector.acks.end()) {
      std::cout << "  " << v->name << ": no acknowledgement within " << a.timeout << " s\n";
      ++missing;
    } else {
      std::cout << "  " << v->name << ": " << (it->second.accepted ? "acknowledged" : "rejected") << " " << verb
                << ", mode " << it->second.mode << "\n";
    }
  }
  std::cout << verb << ": " << (targets.size() - static_cast<size_t>(missing)) << "/" << targets.size() << " acknowledged\n";
  return missing ? kFailed : kOk;
}

}  // namespace

void add_vessel_commands(CLI::App& app, int& exit_code) {
  const std::vector<std::pair<std::string, std::string>> verbs{
      {"deploy", "DEPLOY: start the mission behaviors (helm to DRIVE, mode ACTIVE:SURVEYING)"},
      {"return", "RETURN: head home (mode ACTIVE:RETURNING)"},
      {"station", "STATION: keep station where the vessel is (mode ACTIVE:STATION-KEEPING)"},
      {"allstop", "ALLSTOP: stop and park the helm (mode INACTIVE)"}};
  for (const auto& [name, help] : verbs) {
    auto a = std::make_shared<CommandArgs>();
    CLI::App* sub = app.add_subcommand(name, help);
    sub->add_option("mission", a->mission, "mission file of the launched mission")->required();
    sub->add_option("--vessel", a->vessel, "vessel name, or all")->capture_default_str();
    sub->add_option("--timeout", a->timeout, "seconds to wait for acknowledgements")->capture_default_str()->check(host::number_in(mission::Limits::between(0.1, 3600)));
    sub->footer("Example:\n  forehand " + name + " --vessel all missions/alpha.yaml\n"
                "Exit codes: 0 every addressed vessel acknowledged, 1 some did not, 2 usage error.");
    std::string verb = name;
    for (auto& ch : verb) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    sub->callback([a, verb, &exit_code] { exit_code = send(verb, *a); });
  }
}

}  // namespace forehand::cli
