// forehand status MISSION [--watch]: one screen with every vessel (mode, position, speed, age of
// its last report) and every app's status and warnings, like uMAC, from the shoreside bus.
#include <fhmsg/appcast_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <thread>

#include "host/cli_checks.hpp"
#include "host/process_host.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/mission_args.hpp"

namespace forehand::cli {

namespace {

struct StatusArgs {
  std::string mission;
  double listen = 2.0;
  bool watch = false;
  bool verbose = false;
};

struct Board {
  std::map<std::string, fhmsg::node_report_t> vessels;
  std::map<std::string, fhmsg::appcast_t> apps;  // "node/app"
  int64_t newest = 0;
  int64_t garbled = 0;

  template <class T>
  bool decode(const lcm::ReceiveBuffer* rbuf, T& out) {
    if (out.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) == static_cast<int>(rbuf->data_size)) return true;
    ++garbled;
    return false;
  }
  void on_report(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    fhmsg::node_report_t r;
    if (!decode(rbuf, r)) return;
    vessels[r.name] = r;
    newest = std::max(newest, r.utime);
  }
  void on_appcast(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    fhmsg::appcast_t a;
    if (!decode(rbuf, a)) return;
    apps[a.node + "/" + a.app] = a;
    newest = std::max(newest, a.utime);
  }
};

void print(const Board& b, const mission::Mission& m, bool verbose) {
  const double now = static_cast<double>(b.newest) * 1e-6;
  std::printf("Mission %s (id %s), mission time %.1f s\n\n", m.name.c_str(), m.id.c_str(), now);
  std::printf("%-10s %-26s %9s %9s %7s %6s %8s\n", "VESSEL", "MODE", "X", "Y", "HDG", "SPD", "AGE(s)");
  for (const auto& v : m.vessels) {
    auto it = b.vessels.find(v.name);
    if (it == b.vessels.end()) {
      std::printf("%-10s %-26s\n", v.name.c_str(), "(no report)");
      continue;
    }
    const auto& r = it->second;
    std::printf("%-10s %-26s %9.1f %9.1f %7.1f %6.2f %8.1f\n", r.name.c_str(), r.mode.c_str(), r.x, r.y, r.heading, r.speed,
                now - static_cast<double>(r.utime) * 1e-6);
  }
  std::printf("\n%-24s %8s %8s %8s  %s\n", "APP", "RATE", "ACTUAL", "GARBLED", "STATUS");
  for (const auto& [key, a] : b.apps) {
    const std::string first = a.lines.empty() ? "" : a.lines.front();
    std::printf("%-24s %8.1f %8.1f %8lld  %s\n", key.c_str(), a.rate_hz, a.measured_hz, static_cast<long long>(a.garbled),
                first.substr(0, 70).c_str());
    if (verbose)
      for (size_t i = 1; i < a.lines.size(); ++i) std::printf("%-24s %8s %8s %8s  %s\n", "", "", "", "", a.lines[i].c_str());
    for (const auto& w : a.warnings) std::printf("%-24s %8s %8s %8s  WARNING: %s\n", "", "", "", "", w.c_str());
  }
  if (b.garbled) std::printf("\n%lld garbled message(s) on the shoreside bus\n", static_cast<long long>(b.garbled));
}

int status(const StatusArgs& a) {
  auto m = load_checked(a.mission, std::nullopt, std::nullopt, std::nullopt);
  if (!m) return kUsage;
  const std::string url = mission::udpm_url(*m, m->shoreside_port);
  lcm::LCM bus(url);
  if (!bus.good()) {
    std::cerr << "forehand status: " << host::udpm_failure_message(url) << "\n";
    return kFailed;
  }
  Board board;
  bus.subscribe("NODE_REPORT", &Board::on_report, &board)->setQueueCapacity(10000);
  bus.subscribe("APPCAST", &Board::on_appcast, &board)->setQueueCapacity(10000);
  do {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.listen);
    while (std::chrono::steady_clock::now() < until) bus.handleTimeout(20);
    if (a.watch) std::printf("\033[H\033[2J");
    print(board, *m, a.verbose);
    std::fflush(stdout);
  } while (a.watch && !host::stop_requested());
  return board.vessels.empty() ? kFailed : kOk;
}

}  // namespace

void add_status(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<StatusArgs>();
  CLI::App* sub = app.add_subcommand("status", "show every vessel and app of a launched mission (like uMAC)");
  sub->add_option("mission", a->mission, "mission file of the launched mission")->required();
  sub->add_option("--listen", a->listen, "seconds to listen before printing")->capture_default_str()->check(host::number_in(mission::Limits::between(0.1, 3600)));
  sub->add_flag("--watch", a->watch, "refresh until Ctrl-C");
  sub->add_flag("-v,--verbose", a->verbose, "every status line of every app");
  sub->footer("Example:\n  forehand status missions/fleet/five.yaml --watch\n"
              "Exit codes: 0 vessels heard, 1 nothing heard (is the mission launched?), 2 usage error.");
  sub->callback([a, &exit_code] {
    host::install_stop_handlers();
    exit_code = status(*a);
  });
}

}  // namespace forehand::cli
