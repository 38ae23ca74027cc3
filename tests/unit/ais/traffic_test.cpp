// Tracks from records, the traffic file round trip, replay states (interpolation, dead reckoning,
// dropping silent ships), the local frame's accuracy, and the density grid.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <sstream>

#include "ais/density_grid.hpp"
#include "ais/traffic.hpp"

namespace forehand::ais {
namespace {

Record rec(double t, uint32_t mmsi, double lat, double lon, std::optional<double> sog, std::optional<double> cog) {
  Record r;
  r.time_s = t;
  r.msg.type = 1;
  r.msg.mmsi = mmsi;
  r.msg.lat_deg = lat;
  r.msg.lon_deg = lon;
  r.msg.sog_knots = sog;
  r.msg.cog_deg = cog;
  return r;
}

const LatLon kOrigin{55.70, 12.60};

TEST(AisFrame, LocalCartesianAgreesWithGeodesicDistance) {
  const LocalFrame f(kOrigin);
  const auto& g = GeographicLib::Geodesic::WGS84();
  // Within 10 km the tangent plane's distances are within 1 cm of the geodesic's; 0.1 % at 50 km.
  for (double d : {1000.0, 10000.0, 50000.0}) {
    for (double az : {0.0, 45.0, 90.0, 200.0}) {
      double lat = 0, lon = 0;
      g.Direct(kOrigin.lat, kOrigin.lon, az, d, lat, lon);
      double x = 0, y = 0;
      f.forward({lat, lon}, x, y);
      const double err = std::fabs(std::hypot(x, y) - d);
      EXPECT_LT(err, d <= 10000 ? 0.01 : 1e-3 * d) << d << " m at " << az;
      const LatLon back = f.reverse(x, y);
      EXPECT_NEAR(back.lat, lat, 1e-9);
      EXPECT_NEAR(back.lon, lon, 1e-9);
    }
  }
  EXPECT_THROW(LocalFrame({91, 0}), std::invalid_argument);
  EXPECT_THROW(parse_lat_lon("55.7;12.6"), std::invalid_argument);
  EXPECT_EQ(parse_lat_lon("55.7,12.6").lon, 12.6);
}

TEST(AisTraffic, BuildFilterAndRoundTrip) {
  std::vector<Record> r{rec(100, 1, 55.70, 12.60, 10, 90), rec(110, 1, 55.70, 12.6016, 10, 90), rec(50, 2, 55.71, 12.61, 0, 0),
                        rec(500, 2, 55.71, 12.61, std::nullopt, std::nullopt)};
  Record name;
  name.msg.type = 5;
  name.msg.mmsi = 1;
  name.msg.name = "ALPHA, ONE";
  name.msg.length_m = 120;
  r.push_back(name);
  const Traffic t = build_traffic(r, kOrigin);
  ASSERT_EQ(t.tracks.size(), 2u);
  EXPECT_EQ(t.tracks[0].name, "ALPHA, ONE");
  EXPECT_EQ(t.t0, 50);
  EXPECT_EQ(t.t1, 500);
  EXPECT_NEAR(t.tracks[0].fixes[1].x, 100.3, 0.5);  // 0.0016 deg of longitude at 55.7 N
  EXPECT_NEAR(t.tracks[0].fixes[0].sog_mps.value_or(0), 10 * kKnot, 1e-12);
  ImportFilter f;
  f.from = 60;
  f.lat_max = 55.705;
  EXPECT_EQ(build_traffic(r, kOrigin, f).fixes(), 2u);  // ship 1's two fixes; ship 2 north of the box

  std::stringstream io;
  write_traffic(io, t);
  const Traffic back = read_traffic(io, "t.csv");
  ASSERT_EQ(back.tracks.size(), 2u);
  EXPECT_EQ(back.tracks[0].name, "ALPHA  ONE");
  EXPECT_EQ(back.tracks[0].length_m.value_or(0), 120);
  EXPECT_NEAR(back.tracks[0].fixes[1].x, t.tracks[0].fixes[1].x, 0.01);
  EXPECT_FALSE(back.tracks[1].fixes[1].sog_mps.has_value());
  EXPECT_NEAR(back.origin.lat, kOrigin.lat, 1e-7);

  std::stringstream bad("# forehand-traffic 1\n# origin: 55.7,12.6\nt,mmsi,lat,lon,x,y,sog,cog,heading,name,length\n1,2,3\n");
  try {
    read_traffic(bad, "bad.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:4: expected 11 columns"), std::string::npos) << e.what();
  }
}

Track line_track() {
  // East at 5 m/s, reports at 0, 10 and 300 s (a 290 s gap), then silent.
  Track tr;
  tr.mmsi = 7;
  tr.fixes = {Fix{0, 0, 0, 0, 0, 5.0, 90.0, 90.0}, Fix{10, 0, 0, 50, 0, 5.0, 90.0, 90.0}, Fix{300, 0, 0, 1500, 100, 5.0, 0.0, std::nullopt}};
  return tr;
}

TEST(AisReplay, InterpolatesDeadReckonsAndDrops) {
  const Track tr = line_track();
  ReplayParams p;
  p.max_interpolation_gap = 120;
  p.dead_reckon_limit = 60;
  EXPECT_FALSE(state_at(tr, -1, p));
  const auto mid = state_at(tr, 5, p);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->x, 25, 1e-9);
  EXPECT_NEAR(mid->heading, 90, 1e-9);
  EXPECT_FALSE(mid->dead_reckoned);
  // The 290 s gap is too long to interpolate: dead-reckoned for 60 s, then gone until the next report.
  const auto dr = state_at(tr, 40, p);
  ASSERT_TRUE(dr);
  EXPECT_TRUE(dr->dead_reckoned);
  EXPECT_NEAR(dr->x, 50 + 5 * 30, 1e-9);
  EXPECT_FALSE(state_at(tr, 71, p));
  EXPECT_TRUE(state_at(tr, 300, p));
  const auto after = state_at(tr, 330, p);  // course 0: north
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->y, 100 + 150, 1e-9);
  EXPECT_FALSE(state_at(tr, 361, p));
  // A longer interpolation gap joins the reports; the cursor gives the same answers.
  p.max_interpolation_gap = 600;
  size_t cursor = 0;
  for (double t : {0.0, 5.0, 100.0, 155.0, 299.0, 330.0}) {
    const auto a = state_at(tr, t, p), b = state_at(tr, t, p, &cursor);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) { EXPECT_EQ(a->x, b->x); }
  }
  EXPECT_NEAR(state_at(tr, 155, p)->x, 775, 1e-9);
  // Heading turns the short way round 0/360.
  Track turn;
  turn.fixes = {Fix{0, 0, 0, 0, 0, 1.0, 350.0, 350.0}, Fix{10, 0, 0, 0, 10, 1.0, 10.0, 10.0}};
  EXPECT_NEAR(state_at(turn, 5, p)->heading, 0, 1e-9);
}

TEST(AisDensity, VesselSecondsPerCell) {
  Traffic t;
  t.tracks.push_back(line_track());
  ReplayParams p;
  p.max_interpolation_gap = 120;
  p.dead_reckon_limit = 60;
  const DensityGrid g = density_grid(t, 50, p, 1);
  // Present 0..70 s (10 s reported + 60 s dead-reckoned, 71 samples) and 300..360 s (61 samples).
  EXPECT_NEAR(g.total(), 71 + 61, 1e-9);
  EXPECT_EQ(g.x0, 0);
  EXPECT_EQ(g.nx, 31);  // x 0..1500 m
  EXPECT_NEAR(g.at(0, 0), 10, 1e-9);  // 0..9 s at 5 m/s inside the first 50 m cell
  EXPECT_THROW(density_grid(t, 0, p), std::invalid_argument);
  EXPECT_THROW(density_grid(t, 0.01, p, 1, 1000), std::invalid_argument);
}

// A run's logged poses (the replay's density layer, `forehand ais density RUN_DIR`): sorted, one
// per time, latitude and longitude from the frame, and mapped like recorded ships: a vessel going
// east at 2 m/s for 100 s, reported every 0.5 s (a repeat and one late report among them), spends
// 25 s in each 50 m cell, and nothing past its last report without dead reckoning.
TEST(AisDensity, ARunsLoggedPosesMapLikeRecordedShips) {
  std::vector<geom::TrackPoint> poses;
  for (int i = 200; i >= 0; --i) poses.push_back({0.5 * i, 1.0 * i, 10, 90, 2});
  poses.push_back({50, 100, 10, 90, 2});  // a relayed repeat of t = 50
  const LocalFrame frame({55.7, 12.6});
  const Track tr = track_of_poses("nelson", poses, frame);
  ASSERT_EQ(tr.fixes.size(), 201u);
  EXPECT_EQ(tr.name, "nelson");
  EXPECT_EQ(tr.mmsi, 0u);
  EXPECT_DOUBLE_EQ(tr.fixes.front().t, 0);
  EXPECT_DOUBLE_EQ(tr.fixes.back().x, 200);
  EXPECT_DOUBLE_EQ(*tr.fixes[10].sog_mps, 2);
  EXPECT_DOUBLE_EQ(*tr.fixes[10].cog_deg, 90);
  double x = 0, y = 0;
  frame.forward({tr.fixes.back().lat, tr.fixes.back().lon}, x, y);
  EXPECT_NEAR(x, 200, 1e-6);
  EXPECT_NEAR(y, 10, 1e-6);
  Traffic t;
  t.tracks.push_back(tr);
  ReplayParams p;
  p.dead_reckon_limit = 0;
  const DensityGrid g = density_grid(t, 50, p, 1);
  EXPECT_EQ(g.nx, 5);  // x 0..200 m: the last sample lands on the edge of a fifth cell
  EXPECT_NEAR(g.total(), 101, 1e-9);  // t = 0, 1, ..., 100
  EXPECT_NEAR(g.at(0, 0), 25, 1e-9);  // x 0, 2, ..., 48
  EXPECT_NEAR(g.at(4, 0), 1, 1e-9);   // x = 200 at t = 100 only
}

}  // namespace
}  // namespace forehand::ais
