#include "ivp/all_finite.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "ivp/objective.hpp"

namespace forehand::ivp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The one-pass check against Eigen's cell-by-cell allFinite(), for finite extremes and for one
// value that is not finite at the front, inside and at the end of a grid of the helm's size.
TEST(AllFinite, AgreesWithEigensAllFinite) {
  const double finite[] = {0.0, -0.0, 1e308, -1e308, std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(), 123.456};
  for (double v : finite) {
    const Grid g = Grid::Constant(360, 26, v);
    EXPECT_TRUE(all_finite(g)) << v;
    EXPECT_EQ(all_finite(g), g.allFinite()) << v;
  }
  for (double bad : {kInf, -kInf, kNan}) {
    for (Eigen::Index at : {Eigen::Index{0}, Eigen::Index{4681}, Eigen::Index{360 * 26 - 1}}) {
      Grid g = Grid::Constant(360, 26, 50);
      g(at) = bad;
      EXPECT_FALSE(all_finite(g)) << bad << " at " << at;
      EXPECT_EQ(all_finite(g), g.allFinite()) << bad << " at " << at;
    }
  }
}

TEST(AllFinite, LinesAndEmptyArrays) {
  Line l = Line::LinSpaced(7, -3, 3);
  EXPECT_TRUE(all_finite(l));
  l(6) = -kInf;
  EXPECT_FALSE(all_finite(l));
  EXPECT_TRUE(all_finite(Line()));  // as allFinite(): nothing that is not finite
  EXPECT_EQ(all_finite(Line()), Line().allFinite());
}

}  // namespace
}  // namespace forehand::ivp
