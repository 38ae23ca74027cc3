// forehand ais info|import|density: what an AIS recording holds, its conversion to a traffic file
// in a local frame, and a traffic-density map (vessel-seconds per cell) as SVG.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "ais/density_grid.hpp"
#include "ais/traffic.hpp"
#include "tools/ais/ais_info.hpp"
#include "tools/ais/density_svg.hpp"
#include "tools/forehand/commands.hpp"

namespace forehand::cli {

namespace {

struct AisArgs {
  std::string input, out, origin, from, to, box;
  bool json = false;
  double cell = 50, step = 1, max_gap = 120, dead_reckon = 60;
  int max_px = 800;
};

template <class F>
void guarded(int& exit_code, F body) {
  try {
    exit_code = body();
  } catch (const std::exception& e) {
    std::cerr << "forehand ais: " << e.what() << "\n";
    exit_code = kFailed;
  }
}

double utc_arg(const std::string& opt, const std::string& v) {
  const auto t = ais::parse_iso_utc(v);
  if (!t) throw std::invalid_argument(opt + " '" + v + "' is not a UTC time (YYYY-MM-DDTHH:MM:SSZ)");
  return *t;
}

// "LATMIN,LONMIN,LATMAX,LONMAX"
void box_arg(const std::string& v, ais::ImportFilter& f) {
  std::istringstream is(v);
  double a[4];
  char c[3];
  if (!(is >> a[0] >> c[0] >> a[1] >> c[1] >> a[2] >> c[2] >> a[3]) || c[0] != ',' || c[1] != ',' || c[2] != ',' || !(is >> std::ws).eof() ||
      a[0] > a[2] || a[1] > a[3]) {
    throw std::invalid_argument("--box '" + v + "' is not LATMIN,LONMIN,LATMAX,LONMAX in degrees (e.g. 51.8,4.0,52.0,4.5)");
  }
  f.lat_min = a[0], f.lon_min = a[1], f.lat_max = a[2], f.lon_max = a[3];
}

ais::ImportFilter filter_of(const AisArgs& a) {
  ais::ImportFilter f;
  if (!a.from.empty()) f.from = utc_arg("--from", a.from);
  if (!a.to.empty()) f.to = utc_arg("--to", a.to);
  if (!a.box.empty()) box_arg(a.box, f);
  return f;
}

// The traffic of `a.input` (a recording or a traffic file), filtered, about --origin or else the
// centre of its positions.
ais::Traffic traffic_of(const AisArgs& a, ais::DecodeStats& stats) {
  std::ifstream probe(a.input);
  if (!probe) throw std::runtime_error(a.input + ": cannot open");
  std::string first;
  std::getline(probe, first);
  const ais::ImportFilter f = filter_of(a);
  std::optional<ais::LatLon> origin;
  if (!a.origin.empty()) origin = ais::parse_lat_lon(a.origin);
  std::vector<ais::Record> records;
  if (ais::detect_kind(first) == ais::FileKind::kTraffic) {
    // A traffic file: back to records so the same filter and origin rules apply.
    const ais::Traffic t = ais::load_traffic(a.input, std::nullopt, stats);
    for (const auto& tr : t.tracks) {
      for (const auto& fx : tr.fixes) {
        ais::Record r;
        r.time_s = fx.t;
        r.msg.mmsi = tr.mmsi;
        r.msg.lat_deg = fx.lat, r.msg.lon_deg = fx.lon;
        if (fx.sog_mps) r.msg.sog_knots = *fx.sog_mps / ais::kKnot;
        r.msg.cog_deg = fx.cog_deg, r.msg.heading_deg = fx.heading_deg;
        if (!tr.name.empty()) r.msg.name = tr.name;
        r.msg.length_m = tr.length_m;
        records.push_back(r);
      }
    }
    if (!origin) origin = t.origin;
  } else {
    ais::read_recording_file(a.input, [&](const ais::Record& r) { records.push_back(r); }, stats);
  }
  if (!origin) {
    // The centre of the positions inside the filter.
    ais::Traffic all = ais::build_traffic(records, ais::LatLon{}, f);
    double lat0 = 1e9, lat1 = -1e9, lon0 = 1e9, lon1 = -1e9;
    for (const auto& tr : all.tracks) {
      for (const auto& fx : tr.fixes) lat0 = std::min(lat0, fx.lat), lat1 = std::max(lat1, fx.lat), lon0 = std::min(lon0, fx.lon), lon1 = std::max(lon1, fx.lon);
    }
    if (lat0 > lat1) throw std::runtime_error(a.input + ": no position reports" + (a.box.empty() && a.from.empty() && a.to.empty() ? "" : " inside --from/--to/--box"));
    origin = ais::LatLon{(lat0 + lat1) / 2, (lon0 + lon1) / 2};
  }
  return ais::build_traffic(records, *origin, f);
}

void warn_bad(const ais::DecodeStats& s, const std::string& input) {
  if (!s.bad) return;
  std::cerr << "forehand ais: warning: " << s.bad << " bad line(s) in " << input << " skipped";
  if (!s.bad_lines.empty()) std::cerr << " (first: line " << s.bad_lines[0].line << ": " << s.bad_lines[0].reason << ")";
  std::cerr << "; forehand ais info lists them\n";
}

}  // namespace

void add_ais(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<AisArgs>();
  CLI::App* ais = app.add_subcommand("ais", "recorded AIS traffic: what a recording holds, import to a traffic file, density maps");
  ais->require_subcommand(1);
  ais->footer(
      "Inputs: NMEA 0183 feeds (!AIVDM/!AIVDO lines, NMEA 4.0 tag blocks \\c: time and \\s: source), MarineCadastre CSV\n"
      "(MMSI,BaseDateTime,LAT,LON,...), Danish Maritime Authority CSV (# Timestamp,Type of mobile,MMSI,...), or a\n"
      "traffic file from 'forehand ais import'; the kind is recognised from the first line. Bad lines are counted\n"
      "with their numbers and skipped. Exit codes: 0 ok, 1 unreadable input or bad arguments.");

  CLI::App* info = ais->add_subcommand("info", "ships, time span, messages by type, bad lines and the bounding box of a recording");
  info->add_option("file", a->input, "AIS recording")->required();
  info->add_flag("--json", a->json, "one JSON document");
  info->footer("Example:\n  forehand ais info build/ais_sample/AisHubSample.nmea");
  info->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      const auto i = aistools::scan_ais(a->input);
      if (a->json) std::cout << aistools::info_json(i).dump(2) << "\n";
      else aistools::print_info(std::cout, i);
      return kOk;
    });
  });

  CLI::App* imp = ais->add_subcommand("import", "a recording -> a traffic file (tracks in local x/y metres about an origin) for a mission's traffic: block");
  imp->add_option("file", a->input, "AIS recording")->required();
  imp->add_option("--origin", a->origin, "LAT,LON of local (0, 0), degrees (default: the centre of the positions)");
  imp->add_option("--from", a->from, "first time kept, UTC YYYY-MM-DDTHH:MM:SSZ");
  imp->add_option("--to", a->to, "last time kept, UTC");
  imp->add_option("--box", a->box, "LATMIN,LONMIN,LATMAX,LONMAX: only positions inside");
  imp->add_option("-o,--out", a->out, "traffic file to write")->required();
  imp->footer("Example:\n  forehand ais import aisdk-2023-03-01.csv --origin 55.70,12.60 --box 55.6,12.4,55.8,12.8 -o sound.traffic.csv");
  imp->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      ais::DecodeStats st;
      const ais::Traffic t = traffic_of(*a, st);
      std::ofstream out(a->out);
      if (!out) throw std::runtime_error(a->out + ": cannot write");
      ais::write_traffic(out, t);
      if (!out.flush()) throw std::runtime_error(a->out + ": write failed");
      warn_bad(st, a->input);
      std::printf("%s: %zu ships, %zu fixes, %s .. %s, origin %.6f,%.6f\n", a->out.c_str(), t.tracks.size(), t.fixes(),
                  ais::format_iso_utc(t.t0).c_str(), ais::format_iso_utc(t.t1).c_str(), t.origin.lat, t.origin.lon);
      return kOk;
    });
  });

  CLI::App* den = ais->add_subcommand("density", "traffic-density map (vessel-seconds per cell) of a recording or traffic file, as SVG");
  den->add_option("file", a->input, "AIS recording or traffic file")->required();
  den->add_option("--cell", a->cell, "cell size, metres")->capture_default_str()->check(CLI::PositiveNumber);
  den->add_option("--step", a->step, "seconds between the samples of each ship's replayed path")->capture_default_str()->check(CLI::PositiveNumber);
  den->add_option("--max-gap", a->max_gap, "seconds between reports still interpolated")->capture_default_str()->check(CLI::NonNegativeNumber);
  den->add_option("--dead-reckon", a->dead_reckon, "seconds a ship is dead-reckoned past a report")->capture_default_str()->check(CLI::NonNegativeNumber);
  den->add_option("--origin", a->origin, "LAT,LON of local (0, 0) (default: a traffic file's own, else the centre)");
  den->add_option("--from", a->from, "first time kept, UTC");
  den->add_option("--to", a->to, "last time kept, UTC");
  den->add_option("--box", a->box, "LATMIN,LONMIN,LATMAX,LONMAX: only positions inside");
  den->add_option("--size", a->max_px, "longer side of the map, pixels")->capture_default_str()->check(CLI::Range(50, 4000));
  den->add_option("-o,--out", a->out, "SVG file to write")->required();
  den->add_flag("--json", a->json, "print the grid's figures as JSON");
  den->footer(
      "Each ship's path is replayed as forehand-ais does (interpolated up to --max-gap, dead-reckoned up to\n"
      "--dead-reckon, then dropped) and sampled every --step seconds; each sample adds --step seconds to its cell.\n"
      "Example:\n  forehand ais density build/ais_sample/AisHubSample.nmea --box 51.0,2.5,52.5,6.0 --cell 2000 -o docs/ais_density.svg");
  den->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      ais::DecodeStats st;
      const ais::Traffic t = traffic_of(*a, st);
      ais::ReplayParams p;
      p.max_interpolation_gap = a->max_gap;
      p.dead_reckon_limit = a->dead_reckon;
      const ais::DensityGrid g = ais::density_grid(t, a->cell, p, a->step);
      std::ofstream out(a->out);
      if (!out) throw std::runtime_error(a->out + ": cannot write");
      aistools::SvgOptions o;
      o.title = "Traffic density: " + a->input + " (" + std::to_string(t.tracks.size()) + " ships)";
      o.max_px = a->max_px;
      aistools::write_density_svg(out, g, t.origin, o);
      if (!out.flush()) throw std::runtime_error(a->out + ": write failed");
      warn_bad(st, a->input);
      size_t occupied = 0;
      for (const double v : g.seconds) occupied += v > 0 ? 1 : 0;
      if (a->json) {
        std::cout << nlohmann::json{{"out", a->out}, {"ships", t.tracks.size()}, {"cell_m", g.cell}, {"nx", g.nx}, {"ny", g.ny},
                                    {"x0", g.x0}, {"y0", g.y0}, {"vessel_seconds", g.total()}, {"peak_cell_s", g.peak()},
                                    {"occupied_cells", occupied}}.dump()
                  << "\n";
      } else {
        std::printf("%s: %d x %d cells of %g m, %zu ships, %.0f vessel-seconds, %zu cells occupied, busiest cell %.0f s\n", a->out.c_str(), g.nx,
                    g.ny, g.cell, t.tracks.size(), g.total(), occupied, g.peak());
      }
      return kOk;
    });
  });
}

}  // namespace forehand::cli
