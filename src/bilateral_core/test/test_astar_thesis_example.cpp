// The worked example of thesis section 3.3.1 (Figs. 2-5): a 3-cell wall between x_s and x_t,
// H without chi (eq. (3)), and - as the thesis's figures show - diagonal steps past the
// wall's ends allowed. Rows/columns below are the figure's, row 1 at the top.
#include <gtest/gtest.h>

#include <cmath>

#include "bilateral_core/astar.hpp"

namespace core = bilateral::core;

namespace {
// 7 columns x 7 rows; figure row r, column c -> cell (c, 7 - r).
core::Cell fig(int row, int col) { return {col, 7 - row}; }

core::WeightGrid example_grid(float wall_neighbour_weight = 1.0f) {
  core::Grid g;
  g.nx = 8;
  g.ny = 8;
  g.resolution = 1.0;
  std::vector<uint8_t> free(64, 1);
  std::vector<float> w(64, 1.0f);
  for (int row : {2, 3, 4}) free[fig(row, 4).j * 8 + fig(row, 4).i] = 0;  // the wall
  if (wall_neighbour_weight != 1.0f) {
    // Fig. 6/8: every node next to an obstacle needs the operator's attention.
    for (int row = 1; row <= 5; ++row) {
      for (int col = 3; col <= 5; ++col) {
        const auto c = fig(row, col);
        if (free[c.j * 8 + c.i]) w[c.j * 8 + c.i] = wall_neighbour_weight;
      }
    }
  }
  return core::WeightGrid(g, free, w);
}
}  // namespace

TEST(AStarThesisExample, FGHValuesOfFigure5) {
  const auto wg = example_grid();
  core::AStarPlanner planner(wg);
  core::AStarOptions opt;
  opt.chi = 1.0;  // eq. (3) of section 3.3.1 has no admissibility factor
  opt.allow_corner_cutting = true;
  const core::Cell s = fig(3, 2), t = fig(4, 6);
  const auto r = planner.plan(s, t, opt);
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  // (row, col, G, H) as printed in Fig. 5. The thesis adds diagonal steps as 1.4, so its G
  // lags the exact value by up to 4 x 0.0142 = 0.057 after four diagonals: tolerance 0.06.
  struct V {
    int row, col;
    double G, H;
  };
  const V values[] = {
      {1, 2, 2.8, 5.2}, {1, 3, 2.4, 4.2}, {1, 4, 2.8, 3.8}, {2, 1, 1.4, 5.8}, {2, 2, 1.0, 4.8}, {2, 3, 1.4, 3.8},
      {3, 1, 1.0, 5.4}, {3, 3, 1.0, 3.4}, {3, 5, 5.2, 1.4}, {3, 6, 5.6, 1.0}, {4, 1, 1.4, 5.0}, {4, 2, 1.0, 4.0},
      {4, 3, 1.4, 3.0}, {4, 5, 4.2, 1.0}, {5, 1, 2.4, 5.4}, {5, 2, 2.0, 4.4}, {5, 3, 2.4, 3.4}, {5, 4, 2.8, 2.4},
      {5, 5, 3.8, 1.4}, {6, 3, 4.2, 3.8}, {6, 4, 3.8, 2.8}, {6, 5, 4.2, 2.4},
  };
  for (const V& v : values) {
    const core::Cell c = fig(v.row, v.col);
    EXPECT_NEAR(planner.g(c), v.G, 0.06) << "G at row " << v.row << " col " << v.col << ": " << planner.g(c)
                                         << (planner.closed(c) ? " closed" : " open");
    EXPECT_NEAR(planner.h(c, t, 1.0), v.H, 0.05) << "H at row " << v.row << " col " << v.col;
    EXPECT_NEAR(planner.g(c) + planner.h(c, t, 1.0), v.G + v.H, 0.11) << "F at row " << v.row << " col " << v.col;
  }
  // The wall is never entered.
  for (int row : {2, 3, 4}) EXPECT_FALSE(planner.opened(fig(row, 4)));
  // Final path: x_s, then three diagonal steps and one lateral step: F(x_t) = 1 + 3 sqrt(2) = 5.2.
  EXPECT_NEAR(r.cost, 1.0 + 3.0 * std::sqrt(2.0), 1e-9);
  ASSERT_EQ(r.cells.size(), 5u);
  EXPECT_EQ(r.cells.front(), s);
  EXPECT_EQ(r.cells.back(), t);
  EXPECT_EQ(r.cells[1], fig(4, 3));
  EXPECT_EQ(r.cells[2], fig(5, 4));
}

TEST(AStarThesisExample, WithoutCornerCuttingThePathGoesAroundTheWallEnd) {
  const auto wg = example_grid();
  core::AStarPlanner planner(wg);
  core::AStarOptions opt;
  opt.chi = 1.0;
  const auto r = planner.plan(fig(3, 2), fig(4, 6), opt);
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  // Around the bottom end (row 5) without passing its corners diagonally: 3 + 2 sqrt(2) = 5.83.
  EXPECT_NEAR(r.cost, 3.0 + 2.0 * std::sqrt(2.0), 1e-9);
  for (std::size_t k = 1; k < r.cells.size(); ++k) {
    const auto& a = r.cells[k - 1];
    const auto& b = r.cells[k];
    if (a.i != b.i && a.j != b.j) {  // a diagonal step: both lateral neighbours must be free
      EXPECT_TRUE(wg.traversable(a.j * 8 + b.i) && wg.traversable(b.j * 8 + a.i));
    }
  }
}

TEST(AStarThesisExample, WeightedVariantOfFigure8FindsTheAttendanceFreeDetour) {
  // Weight 23 (eq. (5): 2 max(l, w) + min(l, w) for the 7 x 8 example) next to the wall.
  const auto wg = example_grid(23.0f);
  core::AStarPlanner planner(wg);
  core::AStarOptions opt;
  opt.chi = 1.0;
  opt.allow_corner_cutting = true;
  const auto r = planner.plan(fig(3, 2), fig(4, 6), opt);
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  for (const auto& c : r.cells) {
    EXPECT_EQ(wg.w(c.j * 8 + c.i), 1.0f) << "the path must avoid nodes that need attention";
  }
  // The detour over the top (row 0 of the figure is the grid's top row) costs less than one
  // weighted step, and much more is explored than without weights (Fig. 8 right).
  EXPECT_LT(r.cost, 23.0);
  EXPECT_GT(r.expansions, 20u);
}
