#include "density/lane.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace forehand::density {
namespace {

// The thesis lane: x 60..110, y -270..90 (clockwise as the thesis wrote it).
const std::vector<geom::Vec2> kLane{{60, 90}, {110, 90}, {110, -270}, {60, -270}};

TEST(DensityLane, AcceptsEitherWinding) {
  const ConvexPolygon cw(kLane);
  const ConvexPolygon ccw(std::vector<geom::Vec2>(kLane.rbegin(), kLane.rend()));
  for (const auto* p : {&cw, &ccw}) {
    EXPECT_TRUE(p->contains({85, -75}));
    EXPECT_TRUE(p->contains({60, -75}));  // on the edge
    EXPECT_FALSE(p->contains({59, -75}));
    EXPECT_FALSE(p->contains({85, 91}));
  }
  EXPECT_EQ(cw.vertices(), kLane);
}

struct BadPolygon {
  const char* name;
  std::vector<geom::Vec2> pts;
  const char* says;
};

class DensityLaneRejects : public ::testing::TestWithParam<BadPolygon> {};

TEST_P(DensityLaneRejects, WithAReason) {
  try {
    ConvexPolygon p(GetParam().pts);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().says), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    DensityBad, DensityLaneRejects,
    ::testing::Values(BadPolygon{"TwoPoints", {{0, 0}, {1, 0}}, "at least 3"},
                      BadPolygon{"Repeated", {{0, 0}, {0, 0}, {1, 1}}, "equal"},
                      BadPolygon{"Collinear", {{0, 0}, {1, 0}, {2, 0}}, "one line"},
                      BadPolygon{"Reflex", {{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}}, "not convex"},
                      BadPolygon{"BowTie", {{0, 0}, {10, 10}, {10, 0}, {0, 10}}, "not convex"},
                      BadPolygon{"Pentagram", {{0, 10}, {6, -8}, {-9.5, 3}, {9.5, 3}, {-6, -8}}, "edges cross"}),
    [](const ::testing::TestParamInfo<BadPolygon>& i) { return std::string(i.param.name); });

TEST(DensityLane, RayDistanceToTheEdge) {
  const ConvexPolygon lane(kLane);
  // nelson's outbound and return legs: 310 m to the west and east edges.
  EXPECT_NEAR(*lane.ray_distance({-250, -75}, {1, 0}), 310, 1e-9);
  EXPECT_NEAR(*lane.ray_distance({420, -75}, {-1, 0}), 310, 1e-9);
  EXPECT_FALSE(lane.ray_distance({-250, -75}, {-1, 0}).has_value());  // pointing away
  EXPECT_FALSE(lane.ray_distance({-250, 100}, {1, 0}).has_value());   // passes north of it
  EXPECT_NEAR(*lane.ray_distance({85, -75}, {1, 0}), 0, 1e-12);       // inside
  // A slanted ray: from (0, -75) towards the north-east at 45 degrees meets x = 60 after 60 sqrt 2.
  const geom::Vec2 ne = geom::heading_vector(45);
  EXPECT_NEAR(*lane.ray_distance({0, -75}, ne), 60 * std::sqrt(2.0), 1e-9);
  // Along an edge line from outside: touches at the corner.
  EXPECT_NEAR(*lane.ray_distance({60, 100}, {0, -1}), 10, 1e-9);
}

TEST(DensityLane, DistanceOutsideIsZeroInsideAndToTheNearestEdgeOrCorner) {
  const ConvexPolygon square({{0, 0}, {0, 100}, {100, 100}, {100, 0}});  // clockwise given
  EXPECT_DOUBLE_EQ(square.distance_outside({50, 50}), 0);
  EXPECT_DOUBLE_EQ(square.distance_outside({100, 50}), 0);   // on an edge
  EXPECT_DOUBLE_EQ(square.distance_outside({130, 50}), 30);  // beside an edge
  EXPECT_DOUBLE_EQ(square.distance_outside({103, 104}), 5);  // beyond a corner: 3-4-5
  EXPECT_DOUBLE_EQ(square.distance_outside({-6, -8}), 10);
}

}  // namespace
}  // namespace forehand::density
