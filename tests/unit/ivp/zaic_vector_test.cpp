#include "ivp/zaic_vector.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace forehand::ivp {
namespace {

TEST(DensityZaicVector, InterpolatesAndPadsTheEnds) {
  const Axis speed{0, 5, 26};  // 0, 0.2, ..., 5
  const std::vector<double> xs{0.1, 0.2, 0.3, 5.0};
  const std::vector<double> ys{40, 60, 100, 20};
  const Line v = zaic_vector(speed, xs, ys);
  ASSERT_EQ(v.size(), 26);
  EXPECT_DOUBLE_EQ(v(0), 40);                          // below the first pair: padded
  EXPECT_DOUBLE_EQ(v(1), 60);                          // 0.2 is a pair
  EXPECT_NEAR(v(2), 100 - 80 * (0.1 / 4.7), 1e-9);     // 0.4 between 0.3 and 5.0
  EXPECT_DOUBLE_EQ(v(25), 20);                         // the last pair
  const Line one = zaic_vector(speed, std::vector<double>{2.0}, std::vector<double>{70});
  EXPECT_EQ(one.minCoeff(), 70);
  EXPECT_EQ(one.maxCoeff(), 70);
}

TEST(DensityZaicVector, RejectsBadTables) {
  const Axis speed{0, 5, 26};
  EXPECT_THROW(zaic_vector(speed, std::vector<double>{}, std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(zaic_vector(speed, std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(zaic_vector(speed, std::vector<double>{2, 1}, std::vector<double>{1, 1}), std::invalid_argument);
  EXPECT_THROW(zaic_vector(speed, std::vector<double>{1, 1}, std::vector<double>{1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::ivp
