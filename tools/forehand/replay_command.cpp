// forehand replay RUN_DIR [-o FILE]: one self-contained HTML page replaying a run (map, lane,
// tracks, vessels, encounters, time slider).
#include <filesystem>
#include <iostream>
#include <optional>

#include "host/cli_checks.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/forehand/density_args.hpp"
#include "tools/replay/replay_data.hpp"
#include "tools/replay/replay_html.hpp"
#include "tools/rundir/run_dir.hpp"

namespace forehand::cli {

namespace {

struct ReplayArgs {
  std::string run_dir;
  std::string out;  // default: RUN_DIR/replay.html
  std::optional<double> from, to;
  size_t max_points = replay::ReplayOptions{}.max_points;
  bool quiet = false;
  DensityArgs density;
};

int replay_run(const ReplayArgs& a) {
  replay::ReplayOptions opt;
  opt.from = a.from;
  opt.to = a.to;
  opt.max_points = a.max_points;
  opt.density = a.density.options();
  replay::ReplayData data;
  try {
    data = replay::extract_replay(a.run_dir, opt);
  } catch (const replay::NotARunDir& e) {
    std::cerr << "forehand replay: " << e.what() << "\n";
    return kUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "forehand replay: " << e.what() << "\n";
    return kUsage;
  } catch (const replay::DensityError& e) {
    std::cerr << "forehand replay: " << e.what() << "\n";
    return kFailed;
  }
  for (const auto& w : data.warnings) std::cerr << "forehand replay: warning: " << w << "\n";
  size_t tracks = 0, poses = 0;
  for (const auto& t : data.tracks) {
    tracks += t.poses.empty() ? 0 : 1;
    poses += t.poses.size();
  }
  if (tracks == 0 && data.encounters.empty()) {
    std::cerr << "forehand replay: " << a.run_dir << ": nothing to replay (no track and no encounter could be read"
              << (a.from || a.to ? " within --from/--to" : "") << ")\n";
    return kFailed;
  }
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path(a.run_dir) / "replay.html" : std::filesystem::path(a.out);
  if (std::filesystem::is_directory(out)) {
    std::cerr << "forehand replay: -o " << out.string() << ": is a directory; give the HTML file to write\n";
    return kUsage;
  }
  const std::string page = replay::render_html(data);
  try {
    tools::write_file_atomically(out, page);
  } catch (const std::exception& e) {
    std::cerr << "forehand replay: " << e.what() << "\n";
    return kFailed;
  }
  if (!a.quiet) {
    std::cout << "Replay: " << out.string() << " (" << tracks << " tracks, " << poses << " points, " << data.encounters.size()
              << " encounter events, " << data.polygons.size() << " polygons";
    if (data.density) {
      const auto& g = data.density->grid;
      std::cout << ", density " << g.nx << " x " << g.ny << " cells of " << g.cell << " m from " << data.density->tracks << " tracks";
    }
    std::cout << ", " << (page.size() + 1023) / 1024 << " KiB)\n";
  }
  return kOk;
}

}  // namespace

void add_replay(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand("replay", "write a self-contained HTML replay of a run directory (map, tracks, encounters, time slider)");
  sub->add_option("run_dir", a->run_dir, "run directory written by forehand run or forehand launch")->required();
  sub->add_option("-o,--out", a->out, "HTML file to write (default: RUN_DIR/replay.html)");
  sub->add_option("--from", a->from, "show nothing before this mission time, seconds")->check(host::number_in(mission::Limits::any()));
  sub->add_option("--to", a->to, "show nothing after this mission time, seconds")->check(host::number_in(mission::Limits::any()));
  sub->add_option("--max-points", a->max_points, "most points per track; the ones that shape the track are kept (keeps long runs small)")
      ->capture_default_str()
      ->check(host::whole_number_in(mission::Limits::between(2, 10'000'000)));
  sub->add_flag("-q,--quiet", a->quiet, "no summary line");
  add_density_options(sub, a->density);
  sub->footer(
      "Reads logs/<vessel>.lcmlog (NAV: the tracks; VISUAL: polygons), logs/shoreside.lcmlog (ENCOUNTER events;\n"
      "NODE_REPORT stands in for a vessel whose own log is missing) and mission.yaml (vessels, the density_count\n"
      "lane). The page needs no network: open it in any browser, offline. It opens at the end of the run with\n"
      "the whole tracks drawn; Play replays from the start. A missing or damaged log is a warning, and the rest\n"
      "is still drawn.\n"
      "--density draws the traffic density under the tracks (a checkbox on the page shows or hides it): the\n"
      "grid forehand ais density computes, of the traffic file given (in the mission's frame when the mission has\n"
      "an origin:) or of the run's own NODE_REPORTs (every vessel, recorded ships included), over the whole of it.\n"
      "Example:\n"
      "  forehand run missions/thesis/batch6_density.yaml --duration 1200 --out runs/b6\n"
      "  forehand replay runs/b6 -o runs/b6/replay.html --from 300 --to 900\n"
      "  forehand replay runs/lane --density missions/ais/lane_traffic.csv --cell 25\n"
      "  forehand replay runs/lane --density --cell 50           # the run's own node reports\n"
      "Exit codes: 0 ok (warnings go to stderr), 1 nothing could be read, the file cannot be written or the\n"
      "density layer cannot be made, 2 not a run directory or bad arguments.");
  sub->callback([a, &exit_code] { exit_code = replay_run(*a); });
}

}  // namespace forehand::cli
