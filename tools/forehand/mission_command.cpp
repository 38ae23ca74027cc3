// forehand mission traffic: writes a generated mission file (tools/missiongen).
#include <fstream>
#include <iostream>
#include <memory>

#include "host/cli_checks.hpp"
#include "tools/forehand/commands.hpp"
#include "tools/missiongen/traffic_mission.hpp"

namespace forehand::cli {

namespace {

struct TrafficArgs {
  missiongen::TrafficParams params;
  std::string out;
};

int write_traffic(const TrafficArgs& a) {
  std::string text;
  try {
    text = missiongen::traffic_mission_yaml(a.params);
  } catch (const std::invalid_argument& e) {
    std::cerr << "forehand mission traffic: " << e.what() << "\n";
    return kUsage;
  }
  if (a.out == "-") {
    std::cout << text;
    return kOk;
  }
  std::ofstream file(a.out, std::ios::binary | std::ios::trunc);
  file << text;
  file.close();
  if (!file) {
    std::cerr << "forehand mission traffic: cannot write -o " << a.out << " (does its folder exist?)\n";
    return kFailed;
  }
  std::cout << "forehand mission traffic: wrote " << a.out << " (" << a.params.vessels << " vessels, "
            << missiongen::area_side(a.params) << " m area, seed " << a.params.seed << ")\n";
  return kOk;
}

}  // namespace

void add_mission(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<TrafficArgs>();
  CLI::App* mission = app.add_subcommand("mission", "generate mission files (traffic: N vessels on crossing routes)");
  mission->require_subcommand(1);
  mission->footer("Example:\n  forehand mission traffic --vessels 100 --seed 3 -o traffic100.yaml");

  CLI::App* traffic = mission->add_subcommand(
      "traffic", "N vessels on crossing routes: an ownship with density and avoidance, the others avoiding every vessel");
  auto& p = a->params;
  using mission::Limits;
  traffic->add_option("--vessels", p.vessels, "number of vessels, the ownship included")
      ->required()
      ->check(host::whole_number_in(Limits::between(missiongen::kMinVessels, missiongen::kMaxVessels)));
  traffic->add_option("--seed", p.seed, "seed of the layout, also the mission's seed")
      ->capture_default_str()
      ->check(host::whole_number_in(Limits::between(0, 2147483647)));
  traffic->add_option("--area", p.area, "side of the square area, metres; 0 = 400 m x sqrt(vessels) (one vessel per 400 m x 400 m)")
      ->capture_default_str()
      ->check(host::number_in(Limits::between(0, missiongen::kMaxArea)));
  traffic->add_option("--duration", p.duration, "the mission's duration, seconds")
      ->capture_default_str()
      ->check(host::number_in(Limits::above(0)));
  traffic->add_option("--base-port", p.base_port, "LCM port of the shoreside; vessel i (from 1, the ownship) gets base-port + i")
      ->capture_default_str()
      ->check(host::whole_number_in(Limits::between(1024, 65535)));
  traffic->add_option("-o,--out", a->out, "mission file to write ('-' for standard output)")->required();
  traffic->footer(
      "The ownship 'own' crosses the area west -> east along y = 0 through the traffic zone (the central\n"
      "square of half the area's side) with DensityCount, pTrafficDensity and AvdColregs; vessels v001...\n"
      "shuttle at 1-4 m/s on straight routes through random points of the zone and avoid every vessel. The\n"
      "same options always write the same file.\n"
      "Examples:\n"
      "  forehand mission traffic --vessels 10 --seed 1 -o traffic10.yaml && forehand run traffic10.yaml --duration 300\n"
      "  forehand mission traffic --vessels 1000 --seed 7 --duration 120 -o traffic1000.yaml\n"
      "  forehand mission traffic --vessels 30 --area 3000 -o - | less\n"
      "Exit codes: 0 written, 1 the file cannot be written, 2 bad arguments.");
  traffic->callback([a, &exit_code] { exit_code = write_traffic(*a); });
}

}  // namespace forehand::cli
