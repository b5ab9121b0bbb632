// The influenced mode's r_s step done in place (WeightGrid::set_r_s, AStarPlanner::update) is a
// rebuild bit for bit: after every step of random r_s walks, the grid's traversability equals a
// grid built at that r_s, and the updated planner's plans (status, cost, path, expansions, x_t)
// equal a planner built from scratch, on maps with walls, openings and pillars. Mutations that
// fail it: refreshing the plain nodes and jump bits of the changed nodes only (not of their
// neighbours: 5 failures), and not lowering a row's or column's least weight when a node is
// freed (an inadmissible premium: 109 failures).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "bilateral_core/astar.hpp"
#include "bilateral_core/errors.hpp"

namespace core = bilateral::core;

namespace {
core::ObstacleMap room(std::mt19937_64& rng) {
  // A 6 x 5 m room at 5 cm: a wall with two openings of random width, and a few pillars.
  std::uniform_real_distribution<double> u(0, 1);
  const double g1 = 0.45 + 0.5 * u(rng), g2 = 0.45 + 0.5 * u(rng);
  std::vector<core::Segment> s = {{{0, 2.5}, {1.5, 2.5}}, {{1.5 + g1, 2.5}, {4.0, 2.5}}, {{4.0 + g2, 2.5}, {6, 2.5}}};
  for (int k = 0; k < 3; ++k) {
    const double x = 0.5 + 5 * u(rng), y = 0.5 + 4 * u(rng);
    s.push_back({{x, y}, {x + 0.1, y + 0.1}});
  }
  return core::ObstacleMap::from_segments(s, core::Bounds{{0, 0}, {6, 5}}, 0.05, true);
}
void expect_same_plan(const core::PlanResult& a, const core::PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.expansions, b.expansions);
  EXPECT_EQ(a.target.i, b.target.i);
  EXPECT_EQ(a.target.j, b.target.j);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    EXPECT_EQ(a.cells[k].i, b.cells[k].i);
    EXPECT_EQ(a.cells[k].j, b.cells[k].j);
  }
}
}  // namespace

TEST(IncrementalRs, EveryStepEqualsARebuildBitForBit) {
  std::mt19937_64 rng(7);
  const core::TravelWeightParams wp;
  std::uniform_real_distribution<double> rs(wp.r_i, wp.r_o), x(0.2, 5.8), y(0.2, 4.8);
  int steps = 0, changed_total = 0, redefined = 0;
  for (int map_k = 0; map_k < 4; ++map_k) {
    const auto m = room(rng);
    core::WeightGrid live(m, wp, core::RsMode::InfluencedByRs, wp.r_o);
    core::AStarPlanner planner(live);
    for (int step = 0; step < 12; ++step, ++steps) {
      const double r_s = step % 4 == 3 ? live.r_s() : rs(rng);  // now and then the same r_s again
      const auto changed = live.set_r_s(r_s);
      planner.update(changed);
      changed_total += static_cast<int>(changed.size());
      const core::WeightGrid fresh(m, wp, core::RsMode::InfluencedByRs, r_s);
      const int n = fresh.grid().nx * fresh.grid().ny;
      int differ = 0;
      for (int k = 0; k < n; ++k) differ += live.traversable(k) != fresh.traversable(k);
      ASSERT_EQ(differ, 0) << "map " << map_k << " step " << step << " r_s " << r_s;
      core::AStarPlanner fresh_planner(fresh);
      for (int q = 0; q < 6; ++q) {
        const core::Vec2 s(x(rng), y(rng)), t(x(rng), y(rng));
        const auto a = planner.plan(s, t), b = fresh_planner.plan(s, t);
        redefined += a.status == core::PlanStatus::TargetRedefined;
        expect_same_plan(a, b);
      }
    }
  }
  EXPECT_EQ(steps, 48);
  EXPECT_GT(changed_total, 1000) << "the walks changed traversability";
  EXPECT_GT(redefined, 10) << "some targets were cut off by r_s (x_{h,min} compared too)";
}

TEST(IncrementalRs, OnlyTheInfluencedModeTakesAnRsAndOnlyWithinItsLimits) {
  const auto m = core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}},
                                                  core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
  const core::TravelWeightParams wp;
  core::WeightGrid aware(m, wp, core::RsMode::AwareOfLimits);
  EXPECT_THROW(aware.set_r_s(0.4), core::ParameterError);
  core::WeightGrid influenced(m, wp, core::RsMode::InfluencedByRs, 0.4);
  EXPECT_THROW(influenced.set_r_s(wp.r_i - 0.01), core::ParameterError);
  EXPECT_THROW(influenced.set_r_s(wp.r_o + 0.01), core::ParameterError);
  EXPECT_DOUBLE_EQ(influenced.r_s(), 0.4) << "a refused r_s changes nothing";
  EXPECT_TRUE(influenced.set_r_s(0.4).empty()) << "the same r_s: nothing changes";
}
