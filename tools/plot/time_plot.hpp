#pragma once
// forehand plot: time series of any decoded fields of any channel of a run (alogview's helm
// plots), several vessels on one chart, the helm mode shaded. Reads each vessel's log through the
// log tools (tools/log: the one damage-aware reader and the fingerprint decoder), so a damaged log
// is a warning and what is readable is plotted.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace forehand::plot {

/// One series asked for: "abe:NAV.heading" is vessel abe, channel NAV, field heading (a nested
/// field is dotted: "henry:NODE_REPORT_LOCAL.x", "shoreside:ENCOUNTER.cpa").
struct SeriesSpec {
  std::string vessel, channel, field;
  std::string text() const { return vessel + ":" + channel + "." + field; }
};
/// Parses "vessel:CHANNEL.field"; throws std::invalid_argument naming the text and the form.
SeriesSpec parse_series(const std::string& text);

struct Series {
  SeriesSpec spec;
  std::string type;  // "fhmsg.nav_t"
  std::string unit;  // "deg", "m/s", "m", "%", "s", "" (unknown), from the .lcm member's comment
  std::vector<double> t, v;  // mission seconds and values, one per message in the window
};

/// The helm's shown mode (vehicles/helm/shown_mode.hpp) from `from` to `to`, mission seconds.
struct ModeSpan {
  double from = 0, to = 0;
  std::string mode;
};

struct PlotRequest {
  std::filesystem::path run_dir;
  std::vector<SeriesSpec> series;
  double from = 0, to = std::numeric_limits<double>::infinity();
  /// Whose HELM_STATE shades the chart: "" = the first series' vessel; "none" = no shading.
  std::string mode_vessel;
  std::string title;  // "" = the run directory's name
};

struct PlotData {
  std::string title;
  std::vector<Series> series;
  std::string mode_vessel;        // "" when not shaded
  std::vector<ModeSpan> modes;    // within [t0, t1]
  double t0 = 0, t1 = 1;          // the time axis: the window, clipped to the data
  std::vector<std::string> warnings;  // damaged logs, a mode vessel without HELM_STATE
};

/// Reads every series and the mode spans from `logs/<vessel>.lcmlog` of the run, one pass per log.
/// Throws std::runtime_error naming what is wrong: not a run directory, an unknown vessel (with
/// the vessels it has), channel (with the channels of that log) or field (with the numeric fields of
/// its type), a field that is not a number, a window with no message of a series, an unreadable log.
PlotData read_plot(const PlotRequest& request);

/// Mode changes (time, mode; in time order) as spans over [t0, t1]: each runs to the next change
/// (the last to t1); spans outside the window are dropped and the one in force at t0 starts there.
std::vector<ModeSpan> mode_spans(const std::vector<std::pair<double, std::string>>& changes, double t0, double t1);

/// The unit a .lcm member comment names ("metres per second" -> "m/s", "compass degrees" -> "deg",
/// "percent" -> "%", "metres" -> "m", "seconds" -> "s", "microseconds" -> "us"); "" when none.
std::string unit_of_comment(const std::string& comment);

/// The chart: a time axis in seconds with ticks, one value axis per unit (at most two: the second
/// on the right), a path per series (class "series", data-series = its spec, one point per message;
/// a heading wrapping past north moves instead of drawing), a shaded rect per mode span (class "mode", data-mode, data-from, data-to), a legend of
/// the series and the modes. Throws std::invalid_argument for more than two units.
std::string plot_svg(const PlotData& data);

}  // namespace forehand::plot
