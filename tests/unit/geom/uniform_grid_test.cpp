#include "geom/uniform_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

namespace forehand::geom {
namespace {

std::vector<size_t> found(const UniformGrid& g, const UniformGrid::Cells& c) {
  std::vector<size_t> out;
  g.for_each(c, [&](size_t id) { out.push_back(id); });
  std::sort(out.begin(), out.end());
  return out;
}

TEST(UniformGrid, CellsAreFloorOfCoordinateOverSide) {
  const UniformGrid g(10);
  EXPECT_EQ(g.cells(0, 0, 0, 0), (UniformGrid::Cells{0, 0, 0, 0}));
  EXPECT_EQ(g.cells(9.999, -0.001, 10, -10), (UniformGrid::Cells{0, -1, 1, -1}));  // a boundary belongs to the cell above
  EXPECT_EQ(g.cells(-25, -5, 25, 5), (UniformGrid::Cells{-3, -1, 2, 0}));
  EXPECT_DOUBLE_EQ(g.cells(-25, -5, 25, 5).count(), 12);
}

TEST(UniformGrid, FindsAnItemExactlyOnTheQueryBoxEdge) {
  UniformGrid g(100);
  // Items at the corners of cells; queries whose box ends exactly on them.
  g.insert(1, g.cells(100, 100, 100, 100));
  g.insert(2, g.cells(-100, 0, -100, 0));
  EXPECT_EQ(found(g, g.cells(0, 0, 100, 100)), (std::vector<size_t>{1}));
  EXPECT_EQ(found(g, g.cells(-200, -100, -100, 0)), (std::vector<size_t>{2}));
  EXPECT_TRUE(found(g, g.cells(0, 0, 99.999, 99.999)).empty());
}

TEST(UniformGrid, EraseRemovesFromEveryCellOfTheBox) {
  UniformGrid g(10);
  const auto wide = g.cells(0, 0, 35, 5);
  g.insert(7, wide);
  g.insert(8, g.cells(12, 2, 12, 2));
  EXPECT_EQ(found(g, g.cells(0, 0, 40, 9)), (std::vector<size_t>{7, 7, 7, 7, 8}));  // once per cell
  g.erase(7, wide);
  EXPECT_EQ(found(g, g.cells(0, 0, 40, 9)), (std::vector<size_t>{8}));
}

TEST(UniformGrid, HugeCoordinatesClampToTheOuterCells) {
  UniformGrid g(1);
  g.insert(1, g.cells(1e300, 1e300, 1e300, 1e300));
  g.insert(2, g.cells(-1e300, 0, -1e300, 0));
  const auto far = g.cells(1e299, 1e299, 1e300, 1e300);
  EXPECT_EQ(far.x0, UniformGrid::kMaxIndex);
  EXPECT_EQ(found(g, far), (std::vector<size_t>{1}));
  EXPECT_EQ(found(g, g.cells(-std::numeric_limits<double>::infinity(), -1, -1e200, 1)), (std::vector<size_t>{2}));
}

TEST(UniformGrid, RejectsABadCellSide) {
  EXPECT_THROW(UniformGrid(0), std::invalid_argument);
  EXPECT_THROW(UniformGrid(-1), std::invalid_argument);
  EXPECT_THROW(UniformGrid(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace forehand::geom
