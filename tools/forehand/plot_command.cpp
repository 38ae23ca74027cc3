// forehand plot RUN_DIR vessel:CHANNEL.field ... -o plot.svg: alogview's helm plots as an SVG file
// (tools/plot).
#include <fstream>
#include <iostream>
#include <memory>

#include "host/cli_checks.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/plot/time_plot.hpp"

namespace forehand::cli {

namespace {
struct PlotArgs {
  std::string run_dir, out, modes, title;
  std::vector<std::string> series;
  double from = 0, to = 1e18;
};
}  // namespace

void add_plot(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot = app.add_subcommand("plot", "time series of any fields of any channel of a run as an SVG chart, the helm mode shaded (like alogview)");
  plot->add_option("run_dir", a->run_dir, "a run directory (its logs/VESSEL.lcmlog are read)")->required();
  plot->add_option("series", a->series, "VESSEL:CHANNEL.field, one or more (nested fields dotted), e.g. abe:NAV.heading henry:NAV.heading")
      ->required();
  plot->add_option("-o,--out", a->out, "the SVG file to write")->required();
  plot->add_option("--from", a->from, "first mission second plotted (default: the start)")->check(host::number_in(mission::Limits::at_least(0)));
  plot->add_option("--to", a->to, "last mission second plotted (default: the end)")->check(host::number_in(mission::Limits::at_least(0)));
  plot->add_option("--modes", a->modes, "whose helm mode (HELM_STATE) shades the chart: a vessel, or none (default: the first series' vessel)");
  plot->add_option("--title", a->title, "the chart's title (default: the run directory's name)");
  plot->footer(
      "Each series has one point per message of its channel in the window, at the message's mission time\n"
      "(utime); fields are found by the message's LCM fingerprint (as forehand log csv), units from the\n"
      ".lcm definitions. Up to two units on one chart: the first on the left axis, the second on the right.\n"
      "A damaged log is a warning; what is readable of it is plotted.\n"
      "Examples:\n"
      "  forehand plot runs/heading_step henry:NAV.heading henry:DESIRED.heading -o heading.svg\n"
      "  forehand plot runs/b6 nelson:NAV.speed abe:NAV.speed --from 600 --to 900 -o speeds.svg\n"
      "Exit codes: 0 written, 1 an unknown vessel, channel or field, an unreadable log, nothing in the window,\n"
      "or the file cannot be written; 2 bad arguments.");
  plot->callback([a, &exit_code] {
    try {
      plot::PlotRequest r;
      r.run_dir = a->run_dir;
      for (const auto& s : a->series) r.series.push_back(plot::parse_series(s));
      r.from = a->from;
      r.to = a->to;
      r.mode_vessel = a->modes;
      r.title = a->title;
      const plot::PlotData d = plot::read_plot(r);
      const std::string svg = plot::plot_svg(d);
      for (const auto& w : d.warnings) std::cerr << "forehand plot: warning: " << w << "\n";
      std::ofstream out(a->out, std::ios::binary);
      out << svg;
      out.close();
      if (!out) throw std::runtime_error("cannot write " + a->out);
      size_t points = 0;
      for (const auto& s : d.series) points += s.t.size();
      std::cout << a->out << ": " << d.series.size() << " series, " << points << " points, " << d.modes.size() << " mode span(s), "
                << d.t0 << " - " << d.t1 << " s\n";
      exit_code = kOk;
    } catch (const std::exception& e) {
      std::cerr << "forehand plot: " << e.what() << "\n";
      exit_code = kFailed;
    }
  });
}

}  // namespace forehand::cli
