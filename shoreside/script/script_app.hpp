#pragma once
// forehand-script (uTimerScript): the mission's `script:` list, run by the shoreside group on
// either host, so a step test or a staged scenario is one mission file. Each entry sends a command
// (DEPLOY, RETURN, STATION, ALLSTOP; POKE with its updates, RESET with a pose) to a vessel or all,
// at a mission time, or a delay after a vessel's helm first reports a mode. Commands take the
// CLI's path (COMMAND on the shoreside bus, resent until acknowledged) and so are logged like any
// other.
//
//   script:
//     - {at: 5, vessel: all, command: DEPLOY}
//     - {after: henry=ACTIVE:RETURNING, delay: 30, vessel: henry, command: STATION}
//     - {at: 60, vessel: henry, command: POKE, args: [helm.behaviors.const_hdg.heading=180]}

#include <fhmsg/node_report_t.hpp>

#include <string>
#include <vector>

#include "app/app.hpp"
#include "shoreside/command_sender.hpp"

namespace forehand::shoreside {

struct ScriptEntry {
  double at = -1;            // mission seconds; < 0 when the entry waits for `after`
  std::string after_vessel;  // "" when the entry has `at`
  std::string after_mode;    // the helm mode that vessel's node report must show
  double delay = 0;          // seconds after `after` is seen
  std::string vessel = "all";
  std::string command;
  std::vector<std::string> args;  // POKE's updates, RESET's fields
  std::string path;          // "script[2]", for status and errors
};

/// The mission's script: list, checked: each entry has exactly one of `at` and `after`, a known
/// vessel (or all) and command; throws mission::ConfigError naming the file, line and key. Empty
/// without a script.
std::vector<ScriptEntry> read_script(const mission::Mission& m);

class ScriptApp : public app::App {
 public:
  ScriptApp(const mission::Mission& m, std::vector<ScriptEntry> entries);
  static const app::AppInfo& info();

  void iterate(double now) override;
  double rate_hz() const override { return 4; }
  std::string kind() const override { return "script"; }
  void report(app::Report& out) const override;

 protected:
  void on_attach(app::Bus& bus) override;

 private:
  struct State {
    bool fired = false;
    double due = -1;  // mission time it fires (set when its `after` is seen)
  };
  std::vector<ScriptEntry> entries_;
  std::vector<State> state_;
  std::vector<std::string> vessels_;
  CommandSender commands_;
  std::vector<std::string> log_;       // what fired, for the appcast
  std::vector<std::string> warnings_;  // commands given up
};

}  // namespace forehand::shoreside
