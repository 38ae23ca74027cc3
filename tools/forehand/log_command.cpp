// forehand log info|csv|clip|grep: MOOS's alogscan, alog2csv, alogclip and aloggrep for the LCM
// logs of any run and any channel (tools/log).
#include <algorithm>
#include <iostream>
#include <memory>

#include "host/cli_checks.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/log/log_tools.hpp"

namespace forehand::cli {

namespace {

namespace fs = std::filesystem;

struct LogArgs {
  std::vector<std::string> inputs;
  std::string log, channel, pattern, out;
  std::vector<std::string> fields;
  bool json = false;
  double from = 0, to = 1e18;
};

// A run directory stands for every log in its logs/.
std::vector<fs::path> logs_of(const std::vector<std::string>& inputs) {
  std::vector<fs::path> out;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(fs::path(in) / "logs", ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(fs::path(in) / "logs", ec))
        if (e.path().extension() == ".lcmlog") found.push_back(e.path());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw std::runtime_error(in + ": a run directory with no logs/*.lcmlog");
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::is_directory(in, ec)) {
      throw std::runtime_error(in + ": a directory but not a run directory (no logs/ in it)");
    } else {
      out.emplace_back(in);
    }
  }
  return out;
}

void warn(const std::string& w) {
  if (!w.empty()) std::cerr << "forehand log: warning: " << w << "\n";
}

// Runs `body`, turning its errors into one line and exit code 1.
template <class F>
void guarded(int& exit_code, F body) {
  try {
    exit_code = body();
  } catch (const std::exception& e) {
    std::cerr << "forehand log: " << e.what() << "\n";
    exit_code = kFailed;
  }
}

}  // namespace

void add_log(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<LogArgs>();
  CLI::App* log = app.add_subcommand("log", "look into the LCM logs of any run: channels, any channel as CSV, clip, grep (like alogscan, alog2csv, alogclip, aloggrep)");
  log->require_subcommand(1);
  log->footer(
      "Every message is named and decoded by its LCM fingerprint from the project's lcmtypes/*.lcm, whatever\n"
      "its channel. Times are mission seconds (each message's utime). A cut or corrupt log is a warning naming\n"
      "the damage; everything before it is used.\n"
      "Exit codes: 0 ok, 1 a log cannot be read, an unknown channel or field, or bad arguments.");

  CLI::App* info = log->add_subcommand("info", "channels of each log: type, count, rate, time span, bytes (alogscan)");
  info->add_option("logs", a->inputs, "LCM logs or run directories (every logs/*.lcmlog)")->required();
  info->add_flag("--json", a->json, "one JSON document per log");
  info->footer("Example:\n  forehand log info runs/alpha\n  forehand log info runs/alpha/logs/henry.lcmlog --json");
  info->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      for (const auto& p : logs_of(a->inputs)) {
        const auto s = logtools::scan_log(p);
        if (a->json) {
          std::cout << logtools::scan_json(s).dump(2) << "\n";
        } else {
          logtools::print_scan(s, std::cout);
          std::cout << "\n";
        }
        warn(s.warning);
      }
      return kOk;
    });
  });

  CLI::App* csv = log->add_subcommand("csv", "every message of one channel, a row each, mission time first (alog2csv)");
  csv->add_option("log", a->log, "an LCM log")->required();
  csv->add_option("channel", a->channel, "the channel, e.g. NAV")->required();
  csv->add_option("--fields", a->fields, "only these fields, in this order (nested: report.x)")->delimiter(',');
  csv->add_flag("--json", a->json, "JSON lines instead of CSV (arrays and nested structs kept)");
  csv->footer("Example:\n  forehand log csv runs/alpha/logs/henry.lcmlog NAV --fields x,y,heading,speed > nav.csv");
  csv->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      std::string w;
      logtools::write_channel(a->log, a->channel, a->fields, a->json, std::cout, w);
      warn(w);
      return kOk;
    });
  });

  CLI::App* clip = log->add_subcommand("clip", "copy a mission-time window of a log into a new, valid LCM log (alogclip)");
  clip->add_option("log", a->log, "an LCM log")->required();
  clip->add_option("--from", a->from, "first mission second kept")->check(host::number_in(mission::Limits::at_least(0)));
  clip->add_option("--to", a->to, "last mission second kept")->check(host::number_in(mission::Limits::at_least(0)));
  clip->add_option("-o,--out", a->out, "the new log")->required();
  clip->footer("Example:\n  forehand log clip runs/b6/logs/shoreside.lcmlog --from 600 --to 900 -o window.lcmlog");
  clip->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      if (a->to < a->from) throw std::runtime_error("--to " + std::to_string(a->to) + " is before --from " + std::to_string(a->from));
      if (fs::exists(a->out) && fs::equivalent(a->out, a->log)) throw std::runtime_error("-o would overwrite the log being read");
      std::string w;
      const int64_t n = logtools::clip_log(a->log, a->from, a->to, a->out, w);
      warn(w);
      std::cout << n << " event(s) written to " << a->out << "\n";
      return kOk;
    });
  });

  CLI::App* grep = log->add_subcommand("grep", "messages whose channel or decoded fields match a regular expression (aloggrep)");
  grep->add_option("log", a->log, "an LCM log")->required();
  grep->add_option("pattern", a->pattern, "ECMAScript regular expression, e.g. 'ALLSTOP|collision'")->required();
  grep->footer("Example:\n  forehand log grep runs/b6/logs/shoreside.lcmlog '\"event_class\":\"near_miss\"'\n"
               "Exit codes: 0 something matched, 1 nothing matched (as grep), or an error.");
  grep->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      std::string w;
      const int64_t n = logtools::grep_log(a->log, a->pattern, std::cout, w);
      warn(w);
      return n > 0 ? kOk : kFailed;
    });
  });
}

}  // namespace forehand::cli
