// Position calculation (seed 7.9.5) on synthetic maps: plateaus, regions, ties, borders.
#include <vector>

#include "pbs/core/positioning.h"
#include "tests/test_util.h"

namespace pbs {
namespace {

// A 10 x 8 grid of 1 m cells with its corner at (0, 0): cell (c, r) has centre (c + .5, r + .5).
sdk::GridSpec SmallGrid() {
  sdk::GridSpec g;
  g.cell_m = 1;
  g.cols = 10;
  g.rows = 8;
  return g;
}

struct Synthetic {
  sdk::GridSpec grid = SmallGrid();
  std::vector<float> v = std::vector<float>(80, 0.0f);
  void Set(int c, int r, float x) { v[static_cast<std::size_t>(grid.Index(c, r))] = x; }
  void Block(int c0, int r0, int c1, int r1, float x) {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) Set(c, r, x);
  }
  TargetResult Find(sdk::Vec2 robot = {}, const float* rules = nullptr, float tol = 1e-3f) {
    PositioningScratch s;
    return FindTarget(v.data(), rules, grid, tol, robot, s);
  }
};

TEST(Positioning, OnePlateauGivesItsCentreOfMass) {
  Synthetic m;
  m.Block(2, 3, 4, 5, 0.8f);
  const TargetResult t = m.Find();
  ASSERT_TRUE(t.found);
  EXPECT_DOUBLE_EQ(t.target.x, 3.5);
  EXPECT_DOUBLE_EQ(t.target.y, 4.5);
  EXPECT_EQ(t.region_cells, 9);
  EXPECT_EQ(t.regions, 1);
  EXPECT_FLOAT_EQ(t.max_value, 0.8f);
}

TEST(Positioning, LargestOfSeveralRegionsWins) {
  Synthetic m;
  m.Block(0, 0, 1, 0, 1.0f);                  // 2 cells
  m.Block(5, 4, 7, 6, 1.0f);                  // 9 cells: the chosen one
  m.Block(9, 0, 9, 3, 1.0f);                  // 4 cells
  const TargetResult t = m.Find({0.5, 0.5});  // nearest the smallest: size still wins
  EXPECT_EQ(t.regions, 3);
  EXPECT_EQ(t.region_cells, 9);
  EXPECT_DOUBLE_EQ(t.target.x, 6.5);
  EXPECT_DOUBLE_EQ(t.target.y, 5.5);
}

TEST(Positioning, EqualRegionsGoToTheOneNearestTheRobot) {
  Synthetic m;
  m.Block(1, 1, 2, 2, 1.0f);  // centre (2, 2)
  m.Block(7, 5, 8, 6, 1.0f);  // centre (8, 6)
  EXPECT_DOUBLE_EQ(m.Find({9, 7}).target.x, 8.0);
  EXPECT_DOUBLE_EQ(m.Find({0, 0}).target.x, 2.0);
  EXPECT_DOUBLE_EQ(m.Find({0, 0}).target.y, 2.0);
}

TEST(Positioning, PlateauTouchingTheBorder) {
  Synthetic m;
  m.Block(8, 0, 9, 7, 1.0f);  // the two right columns, full height
  const TargetResult t = m.Find();
  EXPECT_EQ(t.region_cells, 16);
  EXPECT_DOUBLE_EQ(t.target.x, 9.0);
  EXPECT_DOUBLE_EQ(t.target.y, 4.0);
}

TEST(Positioning, AllEqualMapGivesTheGridCentre) {
  Synthetic m;
  const TargetResult t = m.Find({1, 1});
  EXPECT_EQ(t.regions, 1);
  EXPECT_EQ(t.region_cells, 80);
  EXPECT_DOUBLE_EQ(t.target.x, 5.0);
  EXPECT_DOUBLE_EQ(t.target.y, 4.0);
}

TEST(Positioning, DiagonalNeighboursAreOneRegion) {
  Synthetic m;
  m.Set(2, 2, 1);
  m.Set(3, 3, 1);
  m.Set(4, 4, 1);
  m.Set(7, 2, 1);
  m.Set(8, 2, 1);  // a separate region of 2
  const TargetResult t = m.Find();
  EXPECT_EQ(t.regions, 2);
  EXPECT_EQ(t.region_cells, 3);
  EXPECT_DOUBLE_EQ(t.target.x, 3.5);
}

TEST(Positioning, UShapeJoinedBelowIsOneRegion) {
  // Two arms that only meet in the bottom row: the arms' runs must be merged.
  Synthetic m;
  m.Block(1, 0, 6, 0, 1.0f);
  m.Block(1, 1, 1, 6, 1.0f);
  m.Block(6, 1, 6, 6, 1.0f);
  m.Block(8, 5, 9, 7, 1.0f);  // 6 cells, smaller than the U (18)
  const TargetResult t = m.Find();
  EXPECT_EQ(t.regions, 2);
  EXPECT_EQ(t.region_cells, 18);
  // Centre of mass of the U: x symmetric around 4, y = (6 * 0.5 + 2 * sum(1.5 .. 6.5)) / 18.
  EXPECT_DOUBLE_EQ(t.target.x, 4.0);
  EXPECT_NEAR(t.target.y, (6 * 0.5 + 2 * (1.5 + 2.5 + 3.5 + 4.5 + 5.5 + 6.5)) / 18, 1e-12);
}

TEST(Positioning, ToleranceJoinsCellsNearTheMaximum) {
  Synthetic m;
  m.Set(2, 2, 1.0f);
  m.Set(3, 2, 0.9995f);
  m.Set(4, 2, 0.99f);
  EXPECT_EQ(m.Find({}, nullptr, 1e-3f).region_cells, 2);
  EXPECT_EQ(m.Find({}, nullptr, 0.0f).region_cells, 1);
  EXPECT_EQ(m.Find({}, nullptr, 0.02f).region_cells, 3);
}

TEST(Positioning, ExcludedCellsAreNeverChosen) {
  Synthetic m;
  m.Set(2, 2, 1.0f);  // the maximum, excluded below
  m.Set(6, 6, 0.5f);
  std::vector<float> rules(80, 1.0f);
  rules[static_cast<std::size_t>(m.grid.Index(2, 2))] = 0;
  const TargetResult t = m.Find({}, rules.data());
  EXPECT_FLOAT_EQ(t.max_value, 0.5f);
  EXPECT_DOUBLE_EQ(t.target.x, 6.5);
  std::fill(rules.begin(), rules.end(), 0.0f);
  EXPECT_FALSE(m.Find({}, rules.data()).found);
}

TEST(Positioning, RowMaximaRestrictTheSearchWithoutChangingTheAnswer) {
  Synthetic m;
  m.Block(3, 5, 5, 6, 0.7f);
  std::vector<float> row_max(8);
  for (int r = 0; r < 8; ++r) {
    row_max[static_cast<std::size_t>(r)] = -1;
    for (int c = 0; c < 10; ++c)
      row_max[static_cast<std::size_t>(r)] = std::max(
          row_max[static_cast<std::size_t>(r)], m.v[static_cast<std::size_t>(m.grid.Index(c, r))]);
  }
  PositioningScratch s;
  const TargetResult t = FindTarget(m.v.data(), nullptr, m.grid, 1e-3f, {}, s, row_max.data());
  EXPECT_DOUBLE_EQ(t.target.x, 4.5);
  EXPECT_DOUBLE_EQ(t.target.y, 6.0);
  EXPECT_EQ(t.region_cells, 6);
}

}  // namespace
}  // namespace pbs
