// forehand deploy|return|station|allstop|poke|reset: publishes COMMAND on the shoreside bus and
// waits for each addressed vessel's COMMAND_ACK coming back the same way.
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
  std::vector<std::string> args;  // POKE's KEY=VALUE updates, RESET's fields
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
  fhmsg::command_t c{};
  c.utime = 0;
  c.mission_id = m->id;
  c.verb = verb;
  c.sequence = collector.sequence;
  c.sender = "forehand-cli-" + std::to_string(getpid());
  c.args = a.args;
  c.num_args = static_cast<int32_t>(c.args.size());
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
      const auto& ack = it->second;
      std::cout << "  " << v->name << ": " << (ack.accepted ? "acknowledged" : "rejected") << " " << verb << ", mode " << ack.mode;
      if (!ack.detail.empty()) std::cout << " (" << (ack.app.empty() ? "" : ack.app + ": ") << ack.detail << ")";
      std::cout << "\n";
      if (!ack.accepted) ++missing;
    }
  }
  std::cout << verb << ": " << (targets.size() - static_cast<size_t>(missing)) << "/" << targets.size() << " acknowledged"
            << (verb == "POKE" || verb == "RESET" ? " and applied" : "") << "\n";
  return missing ? kFailed : kOk;
}

// The options every vessel command has; returns the subcommand for its own.
CLI::App* add_command(CLI::App& app, const std::string& name, const std::string& help, CommandArgs& a) {
  CLI::App* sub = app.add_subcommand(name, help);
  sub->add_option("mission", a.mission, "mission file of the launched mission")->required();
  sub->add_option("--vessel", a.vessel, "vessel name, or all")->capture_default_str();
  sub->add_option("--timeout", a.timeout, "seconds to wait for acknowledgements")
      ->capture_default_str()
      ->check(host::number_in(mission::Limits::between(0.1, 3600)));
  return sub;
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
    CLI::App* sub = add_command(app, name, help, *a);
    sub->footer("Example:\n  forehand " + name + " --vessel all missions/alpha.yaml\n"
                "Exit codes: 0 every addressed vessel acknowledged, 1 some did not, 2 usage error.");
    std::string verb = name;
    for (auto& ch : verb) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    sub->callback([a, verb, &exit_code] { exit_code = send(verb, *a); });
  }

  auto poke = std::make_shared<CommandArgs>();
  CLI::App* p = add_command(app, "poke", "POKE: change behavior parameters while the mission runs (MOOS updates = VAR)", *poke);
  p->add_option("updates", poke->args, "helm.behaviors.NAME.KEY=VALUE, one or more (applied all or none)")->required();
  p->footer("Each update is checked exactly as the mission file's entry is (the behavior's entry is rebuilt with the\n"
            "new value); the acknowledgement says what changed ('const_hdg.heading: 90 -> 180') or why nothing did.\n"
            "A behavior keeps its state (its duration clock, a waypoint's progress unless its points change).\n"
            "Examples:\n  forehand poke missions/moos/heading_step.yaml --vessel henry helm.behaviors.const_hdg.heading=180\n"
            "  forehand poke MISSION helm.behaviors.waypt_survey.speed=1.5 helm.behaviors.waypt_survey.capture_radius=5\n"
            "Exit codes: 0 every addressed vessel applied it, 1 some refused or did not answer, 2 usage error.");
  p->callback([poke, &exit_code] { exit_code = send("POKE", *poke); });

  auto reset = std::make_shared<CommandArgs>();
  CLI::App* r = add_command(app, "reset", "RESET: put a vessel at a pose and speed (uSimMarine's USM_RESET)", *reset);
  r->add_option("fields", reset->args, "x=.. y=.. heading=.. speed=.. (any of them; the others are kept)")->required();
  r->footer("The simulator answers; the helm goes on from the new pose.\n"
            "Example:\n  forehand reset missions/fleet/five.yaml --vessel abe x=0 y=-50 heading=90 speed=0\n"
            "Exit codes: 0 every addressed vessel was reset, 1 some refused or did not answer, 2 usage error.");
  r->callback([reset, &exit_code] { exit_code = send("RESET", *reset); });
}

}  // namespace forehand::cli
