#include "ivp/domain.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "ivp/domain_limits.hpp"

namespace forehand::ivp {
namespace {

std::string error_of(double low, double high, double step) {
  try {
    Axis::from_step("speed", low, high, step);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(DomainLimits, AxisAtTheLimitIsAcceptedOneMoreIsNot) {
  EXPECT_EQ(Axis::from_step("speed", 0, 9999.9, 0.1).n, kMaxAxisPoints);
  EXPECT_EQ(error_of(0, 10000, 0.1), "speed: step 0.1 gives 100001 points from 0 to 10000, over the limit of 100000 (use a larger step)");
}

// Steps so small that the point count passes 2^31 must not overflow into a small int.
TEST(DomainLimits, NoIntOverflowForTinySteps) {
  EXPECT_EQ(error_of(0, 5, 1e-7), "speed: step 1e-07 gives 50000001 points from 0 to 5, over the limit of 100000 (use a larger step)");
  EXPECT_EQ(error_of(0, 50, 1e-300), "speed: step 1e-300 gives 5e+301 points from 0 to 50, over the limit of 100000 (use a larger step)");
}

TEST(DomainLimits, CellCap) {
  const Axis course = Axis::from_step("course", 0, 359, 1);
  EXPECT_EQ(domain_of(course, Axis::from_step("speed", 0, 5, 0.2)).size(), 360 * 26);
  EXPECT_EQ(domain_of(Axis{0, 999, 1000}, Axis{0, 999, 1000}).size(), 1'000'000);
  try {
    domain_of(course, Axis::from_step("speed", 0, 5, 0.001));
    FAIL() << "1800360 cells accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "course x speed: 360 x 5001 = 1800360 cells, over the limit of 1000000 (use larger steps)");
  }
  // Two axes at their own limit: 10^10 cells, counted without int overflow.
  EXPECT_THROW(domain_of(Axis{0, 1, kMaxAxisPoints}, Axis{0, 1, kMaxAxisPoints}), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::ivp
