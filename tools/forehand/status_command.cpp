// forehand status MISSION [--watch]: one screen with every vessel (mode, position, speed, age of
// its last report) and every app's status and warnings, like uMAC, from the shoreside bus, and
// what is missing against the mission (tools/status).
#include <fhmsg/appcast_t.hpp>
#include <fhmsg/node_report_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <thread>

#include "host/appcast.hpp"
#include "host/cli_checks.hpp"
#include "mission/config_error.hpp"
#include "mission/mission_digest.hpp"
#include "host/process_host.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/mission_args.hpp"
#include "tools/status/status_board.hpp"

namespace forehand::cli {

namespace {

struct StatusArgs {
  std::string mission;
  double listen = 2.0;
  bool watch = false;
  bool verbose = false;
  bool vessels_only = false;
  double stale = 0;  // mission seconds without an APPCAST before an app is suspect; 0: 5 of its periods
};

// Decodes what the shoreside bus carries into the board; a message that does not decode is counted.
struct Listener {
  tools::StatusBoard board;

  template <class T>
  bool decode(const lcm::ReceiveBuffer* rbuf, T& out) {
    if (out.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) == static_cast<int>(rbuf->data_size)) return true;
    ++board.garbled;
    return false;
  }
  void on_report(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    fhmsg::node_report_t r;
    if (decode(rbuf, r)) board.add(r);
  }
  void on_appcast(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    fhmsg::appcast_t a;
    if (decode(rbuf, a)) board.add(a, std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
  }
};

// Terminal width for --watch (the COLUMNS a shell exports, else the tty's, else 120).
int terminal_columns() {
  winsize w{};
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  if (const char* c = std::getenv("COLUMNS")) {
    const int n = std::atoi(c);
    if (n > 0) return n;
  }
  return 120;
}

// Below this width the app table does not fit: --watch shows the vessels and the warnings only.
constexpr int kNarrow = 100;

void print(const tools::StatusBoard& b, const mission::Mission& m, const tools::MissionHealth& health, bool verbose,
           bool vessels_only) {
  const double now = b.now();
  std::printf("Mission %s (id %s), mission time %.1f s\n\n", m.name.c_str(), m.id.c_str(), now);
  std::printf("%-10s %-26s %9s %9s %7s %6s %8s\n", "VESSEL", "MODE", "X", "Y", "HDG", "SPD", "AGE(s)");
  for (const auto& v : m.vessels) {
    auto it = b.vessels.find(v.name);
    if (it == b.vessels.end()) {
      std::printf("%-10s %-26s\n", v.name.c_str(), "(no report)");
      continue;
    }
    const auto& r = it->second;
    // The mode in a node report is the helm's last word: with the helm silent it may be long gone.
    const std::string mode = health.helm_stale(v.name) ? r.mode + " (stale)" : r.mode;
    std::printf("%-10s %-26s %9.1f %9.1f %7.1f %6.2f %8.1f\n", r.name.c_str(), mode.c_str(), r.x, r.y, r.heading, r.speed,
                now - static_cast<double>(r.utime) * 1e-6);
  }
  if (!vessels_only) {
    std::printf("\n%-24s %8s %8s %8s  %s\n", "APP", "RATE", "ACTUAL", "GARBLED", "STATUS");
    for (const auto& [key, a] : b.apps) {
      const std::string first = a.lines.empty() ? "" : a.lines.front();
      std::printf("%-24s %8.1f %8.1f %8lld  %s\n", key.c_str(), a.rate_hz, a.measured_hz,
                  static_cast<long long>(a.garbled), first.substr(0, 70).c_str());
      if (verbose)
        for (size_t i = 1; i < a.lines.size(); ++i) std::printf("%-24s %8s %8s %8s  %s\n", "", "", "", "", a.lines[i].c_str());
      for (const auto& w : a.warnings) std::printf("%-24s %8s %8s %8s  WARNING: %s\n", "", "", "", "", w.c_str());
    }
  }
  const auto problems = health.warnings();
  if (!problems.empty()) {
    std::printf("\n");
    for (const auto& w : problems) std::printf("WARNING: %s\n", w.c_str());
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
  std::vector<tools::ExpectedApp> expected;
  try {
    expected = tools::expected_apps(*m);
  } catch (const mission::ConfigError& e) {
    std::cerr << "forehand status: " << e.what() << "\n";
    return kUsage;
  }
  const tools::MissionIdentity identity{m->id, mission::mission_digest(*m)};
  Listener l;
  bus.subscribe("NODE_REPORT", &Listener::on_report, &l)->setQueueCapacity(10000);
  bus.subscribe("APPCAST", &Listener::on_appcast, &l)->setQueueCapacity(10000);
  do {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.listen);
    while (std::chrono::steady_clock::now() < until) bus.handleTimeout(20);
    if (a.watch) std::printf("\033[H\033[2J");
    const bool narrow = a.watch && terminal_columns() < kNarrow;
    print(l.board, *m, tools::mission_health(l.board, expected, a.stale, identity), a.verbose, a.vessels_only || narrow);
    std::fflush(stdout);
  } while (a.watch && !host::stop_requested());
  return l.board.vessels.empty() ? kFailed : kOk;
}

}  // namespace

void add_status(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<StatusArgs>();
  CLI::App* sub = app.add_subcommand("status", "show every vessel and app of a launched mission (like uMAC)");
  sub->add_option("mission", a->mission, "mission file of the launched mission")->required();
  sub->add_option("--listen", a->listen, "seconds to listen before printing")->capture_default_str()->check(host::number_in(mission::Limits::between(0.1, 3600)));
  sub->add_flag("--watch", a->watch, "refresh until Ctrl-C");
  sub->add_flag("-v,--verbose", a->verbose, "every status line of every app");
  sub->add_flag("--vessels", a->vessels_only, "the vessels and warnings only (--watch does so by itself on a terminal under 100 columns)");
  sub->add_option("--stale", a->stale,
                  "mission seconds without an APPCAST after which an app is reported silent (default: 5 of the app's\n"
                  "APPCAST periods; an app sends one about every wall second, so 5 s at warp 1, 50 s at warp 10)")
      ->check(host::number_in(mission::Limits::between(1, 3600)));
  sub->footer("Every app the mission runs (the shoreside's and each vessel's apps:) is checked: one never heard,\n"
              "or silent for more than --stale mission seconds, is a WARNING line, and a vessel whose helm is\n"
              "silent shows its mode as '(stale)'. APPCASTs of another mission (another id, or another file\n"
              "with this id) and two processes sending as one app at once (two launches of a vessel name) are\n"
              "WARNING lines too.\n"
              "Example:\n  forehand status missions/fleet/five.yaml --watch\n"
              "Exit codes: 0 vessels heard, 1 nothing heard (is the mission launched?), 2 usage error.");
  sub->callback([a, &exit_code] {
    host::install_stop_handlers();
    exit_code = status(*a);
  });
}

}  // namespace forehand::cli
