// forehand ais info|import|density: what an AIS recording holds, its conversion to a traffic file
// in a local frame, and a traffic-density map (vessel-seconds per cell) as SVG.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "ais/density_grid.hpp"
#include "ais/traffic.hpp"
#include "tools/ais/ais_info.hpp"
#include "tools/ais/density_svg.hpp"
#include "tools/ais/traffic_input.hpp"
#include "tools/forehand/commands.hpp"

namespace forehand::cli {

namespace {

struct AisArgs {
  std::string input, out, origin, from, to, box;
  bool json = false;
  double cell = 50, step = 1, max_gap = 120;
  std::optional<double> dead_reckon;  // default: 60 s for recordings, 0 for a run's own reports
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

aistools::TrafficQuery query_of(const AisArgs& a) { return {a.input, a.origin, a.from, a.to, a.box}; }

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
      if (std::filesystem::is_directory(a->input)) throw std::invalid_argument(a->input + ": a directory; import reads an AIS recording");
      const aistools::TrafficInput in = aistools::read_traffic_input(query_of(*a));
      const ais::Traffic& t = in.traffic;
      std::ofstream out(a->out);
      if (!out) throw std::runtime_error(a->out + ": cannot write");
      ais::write_traffic(out, t);
      if (!out.flush()) throw std::runtime_error(a->out + ": write failed");
      warn_bad(in.stats, a->input);
      std::printf("%s: %zu ships, %zu fixes, %s .. %s, origin %.6f,%.6f\n", a->out.c_str(), t.tracks.size(), t.fixes(),
                  ais::format_iso_utc(t.t0).c_str(), ais::format_iso_utc(t.t1).c_str(), t.origin.lat, t.origin.lon);
      return kOk;
    });
  });

  CLI::App* den = ais->add_subcommand("density", "traffic-density map (vessel-seconds per cell) of a recording or traffic file, as SVG");
  den->add_option("file", a->input, "AIS recording, traffic file, or a run directory (its logged node reports)")->required();
  den->add_option("--cell", a->cell, "cell size, metres")->capture_default_str()->check(CLI::PositiveNumber);
  den->add_option("--step", a->step, "seconds between the samples of each ship's replayed path")->capture_default_str()->check(CLI::PositiveNumber);
  den->add_option("--max-gap", a->max_gap, "seconds between reports still interpolated")->capture_default_str()->check(CLI::NonNegativeNumber);
  den->add_option("--dead-reckon", a->dead_reckon, "seconds a ship is dead-reckoned past a report (default: 60; a run directory: 0)")
      ->check(CLI::NonNegativeNumber);
  den->add_option("--origin", a->origin, "LAT,LON of local (0, 0) (default: a traffic file's own, else the centre)");
  den->add_option("--from", a->from, "first time kept, UTC");
  den->add_option("--to", a->to, "last time kept, UTC");
  den->add_option("--box", a->box, "LATMIN,LONMIN,LATMAX,LONMAX: only positions inside");
  den->add_option("--size", a->max_px, "longer side of the map, pixels")->capture_default_str()->check(CLI::Range(50, 4000));
  den->add_option("-o,--out", a->out, "SVG file to write; a name ending in .json gets the grid itself (every cell's vessel-seconds)")->required();
  den->add_flag("--json", a->json, "print the grid's figures as JSON");
  den->footer(
      "Each ship's path is replayed as forehand-ais does (interpolated up to --max-gap, dead-reckoned up to\n"
      "--dead-reckon, then dropped) and sampled every --step seconds; each sample adds --step seconds to its cell.\n"
      "A run directory maps every vessel's NODE_REPORTs of its shoreside log (mission seconds, the run's frame);\n"
      "forehand replay RUN_DIR --density draws the same grid as a layer of the replay page.\n"
      "Examples:\n  forehand ais density build/ais_sample/AisHubSample.nmea --box 51.0,2.5,52.5,6.0 --cell 2000 -o docs/ais_density.svg\n"
      "  forehand ais density runs/lane --cell 50 -o grid.json");
  den->callback([a, &exit_code] {
    guarded(exit_code, [&] {
      const aistools::TrafficInput in = aistools::read_traffic_input(query_of(*a));
      const ais::Traffic& t = in.traffic;
      const ais::DensityGrid g = ais::density_grid(t, a->cell, aistools::density_params(in, a->max_gap, a->dead_reckon), a->step);
      const bool grid_out = a->out.size() >= 5 && a->out.compare(a->out.size() - 5, 5, ".json") == 0;
      std::ofstream out(a->out);
      if (!out) throw std::runtime_error(a->out + ": cannot write");
      if (grid_out) {
        out << aistools::grid_json(g).dump() << "\n";
      } else {
        aistools::SvgOptions o;
        o.title = "Traffic density: " + a->input + " (" + std::to_string(t.tracks.size()) + (in.run ? " vessels)" : " ships)");
        o.max_px = a->max_px;
        aistools::write_density_svg(out, g, t.origin, o);
      }
      if (!out.flush()) throw std::runtime_error(a->out + ": write failed");
      for (const auto& w : in.warnings) std::cerr << "forehand ais: warning: " << w << "\n";
      warn_bad(in.stats, a->input);
      nlohmann::json j = aistools::grid_json(g);
      j.erase("seconds");
      if (a->json) {
        j["out"] = a->out;
        j["ships"] = t.tracks.size();
        std::cout << j.dump() << "\n";
      } else {
        std::printf("%s: %d x %d cells of %g m, %zu %s, %.0f vessel-seconds, %zu cells occupied, busiest cell %.0f s\n", a->out.c_str(), g.nx,
                    g.ny, g.cell, t.tracks.size(), in.run ? "vessels" : "ships", g.total(), j["occupied_cells"].get<size_t>(), g.peak());
      }
      return kOk;
    });
  });
}

}  // namespace forehand::cli
