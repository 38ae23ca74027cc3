// AIS decoding speed: sentences decoded a second on one core (target: over a million), against a
// baseline measured in the same run (only the NMEA checksum of the same lines: the least work any
// decoder must do). Also prints the local frame's accuracy (GeographicLib LocalCartesian against
// geodesic distances) for the README.
//   build/bin/bench_ais [--benchmark_min_time=1]
#include <benchmark/benchmark.h>

#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ais/decoder.hpp"
#include "ais/local_frame.hpp"
#include "ais/nmea.hpp"

namespace {

using namespace forehand::ais;

// A feed like a receiver's: 1 in 10 messages static (type 5, two fragments), the rest positions
// of class A and B ships, tag-blocked. Built from the real sample's lines when present, else from
// fixed lines of the same kinds.
std::vector<std::string> feed() {
  std::vector<std::string> lines;
  std::ifstream in(FOREHAND_SOURCE_DIR "/build/ais_sample/AisHubSample.nmea");
  for (std::string l; std::getline(in, l);) lines.push_back("\\s:bench,c:1700000000*" + std::string("00") + "\\" + l);
  // Tag-block checksums computed properly.
  for (auto& l : lines) {
    const std::string body = "s:bench,c:1700000000";
    char hh[3];
    std::snprintf(hh, sizeof hh, "%02X", nmea_checksum(body));
    l.replace(l.find('*') + 1, 2, hh);
  }
  if (lines.empty()) {
    lines = {"!AIVDM,1,1,,A,13HOI:0P0000VOHLCnHQKwvL05Ip,0*23", "!AIVDM,1,1,,B,B43JRq00LhTWc5VejDI>wwWUoP06,0*29",
             "!AIVDM,2,1,9,B,53nFBv01SJ<thHp6220H4heHTf2222222222221?50:454o<`9QSlUDp,0*09", "!AIVDM,2,2,9,B,888888888888880,2*2E"};
  }
  std::vector<std::string> out;
  while (out.size() < 100000) out.insert(out.end(), lines.begin(), lines.end());
  return out;
}

const std::vector<std::string>& lines() {
  static const std::vector<std::string> l = feed();
  return l;
}

void BM_ChecksumOnly(benchmark::State& state) {
  const auto& l = lines();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nmea_checksum(l[i]));
    if (++i == l.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ChecksumOnly);

void BM_DecodeSentences(benchmark::State& state) {
  const auto& l = lines();
  NmeaDecoder dec;
  size_t i = 0, n = 0;
  for (auto _ : state) {
    auto m = dec.feed(l[i], ++n);
    benchmark::DoNotOptimize(m);
    if (++i == l.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["bad"] = static_cast<double>(dec.stats().bad);
}
BENCHMARK(BM_DecodeSentences);

void print_frame_accuracy() {
  const LatLon origin{55.70, 12.60};  // Copenhagen
  const LocalFrame f(origin);
  const auto& g = GeographicLib::Geodesic::WGS84();
  std::printf("Local frame (GeographicLib LocalCartesian, origin 55.70 N 12.60 E): |tangent-plane distance - geodesic distance|, worst of 8 bearings\n");
  for (double d : {1000.0, 5000.0, 10000.0, 20000.0, 50000.0, 100000.0}) {
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
      double lat = 0, lon = 0, x = 0, y = 0;
      g.Direct(origin.lat, origin.lon, 45.0 * k, d, lat, lon);
      f.forward({lat, lon}, x, y);
      worst = std::max(worst, std::fabs(std::hypot(x, y) - d));
    }
    std::printf("  %6.0f km: %.4f m (%.2g of the distance)\n", d / 1000, worst, worst / d);
  }
}

}  // namespace

int main(int argc, char** argv) {
  print_frame_accuracy();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
