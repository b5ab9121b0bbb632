// The door room of the experiment (5 x 6 m, two walls with a 0.7 m opening): the three ways
// r_s may act on the planner (Fig. 7), the unreachable target (Fig. 4 right, III-C), d_obs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bilateral_core/astar.hpp"
#include "bilateral_core/errors.hpp"

namespace core = bilateral::core;
using core::Vec2;

namespace {
// Walls along y = 3 from the room walls to a 0.7 m opening centred at x = 2.5.
core::ObstacleMap door_room(double res = 0.1) {
  core::Bounds b{{0, 0}, {5, 6}};
  return core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}}, b, res, true);
}
bool passes_door(const core::PlanResult& r) {
  for (std::size_t k = 1; k < r.points.size(); ++k) {
    if ((r.points[k - 1].y() - 3.0) * (r.points[k].y() - 3.0) <= 0 && std::abs(r.points[k].x() - 2.5) < 0.35)
      return true;
  }
  return false;
}
}  // namespace

TEST(DoorRoom, ObstacleDistanceIsExact) {
  const auto m = door_room();
  EXPECT_DOUBLE_EQ(m.d_obs(Vec2(2.5, 3.0)), 0.35);
  EXPECT_DOUBLE_EQ(m.d_obs(Vec2(1.0, 3.4)), 0.4);
  EXPECT_DOUBLE_EQ(m.d_obs(Vec2(0.2, 1.0)), 0.2);                      // room wall
  EXPECT_NEAR(m.d_obs(Vec2(2.5, 3.5)), std::hypot(0.35, 0.5), 1e-12);  // to the wall's end
  EXPECT_DOUBLE_EQ(m.d_obs(Vec2(2.5, 2.0), Vec2(2.5, 4.0)), 0.35);     // straight through the door
  EXPECT_DOUBLE_EQ(m.d_obs(Vec2(1.0, 2.0), Vec2(1.0, 4.0)), 0.0);      // through the wall
}

// d_obs folds the segments' squared distances and takes one square root: it must equal, bit
// for bit, the least of geometry.hpp's distance() to each segment (degenerate ones included),
// or the weight grids and every result computed from them would move.
TEST(ObstacleMap, SegmentDistanceEqualsTheLeastSegmentDistanceBitForBit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 7);
  std::vector<core::Segment> segs;
  for (int k = 0; k < 40; ++k) segs.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
  segs.push_back({{1, 1}, {1, 1}});
  const auto m = core::ObstacleMap::from_segments(segs, core::Bounds{{-1, -1}, {7, 7}}, 0.05, false);
  int differ = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec2 p(u(rng), u(rng));
    double best = INFINITY;
    for (const auto& s : m.segments()) best = std::min(best, core::distance(s, p));
    differ += best != m.d_obs(p);
  }
  EXPECT_EQ(differ, 0);
}

// The weight grid computes d_obs a row at a time (ObstacleMap::d_obs_row, segment by segment):
// every node's value must be d_obs at its point, bit for bit, or the grids and everything
// computed from them would move. Mutation checked: the row's points as x0 + i * step computed
// by accumulation (x += step) differ on 90 % of the random map's nodes and 1099 of the door's.
TEST(ObstacleMap, RowDistancesEqualThePointDistancesBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 7);
  std::vector<core::Segment> segs;
  for (int k = 0; k < 25; ++k) segs.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
  segs.push_back({{1, 1}, {1, 1}});    // degenerate
  segs.push_back({{2, 0.5}, {2, 5}});  // vertical
  segs.push_back({{0.5, 4}, {6, 4}});  // horizontal
  const auto random_map = core::ObstacleMap::from_segments(segs, core::Bounds{{-1, -1}, {7, 7}}, 0.05, false);
  const core::Grid g = core::grid_for(random_map);
  std::vector<double> row(static_cast<size_t>(g.nx));
  int row_differ = 0;
  for (int j = 0; j < g.ny; ++j) {
    random_map.d_obs_row(g.origin.x(), g.resolution, g.origin.y() + j * g.resolution, g.nx, row.data());
    for (int i = 0; i < g.nx; ++i) row_differ += row[i] != random_map.d_obs(g.point(i, j));
  }
  EXPECT_EQ(row_differ, 0);
  const auto door = door_room(0.01);
  const core::WeightGrid wg(door, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  int differ = 0;
  for (int j = 0; j < wg.grid().ny; ++j)
    for (int i = 0; i < wg.grid().nx; ++i)
      differ += wg.d_obs(wg.grid().index(i, j)) != static_cast<float>(door.d_obs(wg.grid().point(i, j)));
  EXPECT_EQ(differ, 0);
}

// The door's weight band lies across every row near the wall but the door's own: the rows'
// premium (axis_premium) pays for it in h, so A* no longer floods the start's half of the room
// with g + h below the door's premium (before: 153k of the 301k nodes at 1 cm). Mutation
// checked: without the row and column premium, 140k expansions (with the jumps; 153k without).
TEST(DoorRoom, TheDoorsPremiumIsInTheHeuristicNotInTheSearch) {
  const auto m = door_room(0.01);
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  core::AStarPlanner planner(wg);
  const auto r = planner.plan(Vec2(1.0, 1.0), Vec2(4.0, 5.0));
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  EXPECT_TRUE(passes_door(r));
  const std::size_t nodes = static_cast<std::size_t>(wg.grid().nx) * wg.grid().ny;
  EXPECT_LT(r.expansions, nodes / 10) << r.expansions << " of " << nodes;
}

TEST(DoorRoom, GridMatchesFigure4) {
  const auto m = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {5, 5}}, 0.1, true);
  const core::Grid g = core::grid_for(m);
  EXPECT_EQ(g.nx, 51);
  EXPECT_EQ(g.ny, 51);
}

TEST(DoorRoom, AwareOfLimitsPlansThroughTheDoorCentred) {
  const auto m = door_room();
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  core::AStarPlanner p(wg);
  const auto r = p.plan(Vec2(1.0, 1.0), Vec2(4.0, 5.0));
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  EXPECT_TRUE(passes_door(r));
  // The alpha term centres the path in the opening.
  for (const auto& q : r.points) {
    if (std::abs(q.y() - 3.0) < 1e-9) {
      EXPECT_NEAR(q.x(), 2.5, 0.051);
    }
  }
  EXPECT_NEAR(r.points.front().x(), 1.0, 1e-9);
  EXPECT_NEAR(r.points.back().y(), 5.0, 1e-9);
}

TEST(DoorRoom, InfluencedByRsEndsAtLeastHInFrontOfTheWall) {
  const auto m = door_room();
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::InfluencedByRs, 0.62);
  core::AStarPlanner p(wg);
  const auto r = p.plan(Vec2(1.0, 1.0), Vec2(1.0, 5.0));
  ASSERT_EQ(r.status, core::PlanStatus::TargetRedefined);
  EXPECT_FALSE(passes_door(r));
  // x_{h,min}: the reachable node nearest the target, just below the r_s band of the wall.
  const Vec2 end = r.points.back();
  EXPECT_NEAR(end.x(), 1.0, 0.11);
  EXPECT_LT(end.y(), 3.0 - 0.62);
  EXPECT_GT(end.y(), 3.0 - 0.62 - 0.11);
}

TEST(DoorRoom, IgnoringRsTakesTheShortestPathAlongTheWallEnd) {
  const auto m = door_room();
  const core::WeightGrid aware(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  const core::WeightGrid ignoring(m, core::TravelWeightParams{}, core::RsMode::IgnoringRs);
  core::AStarPlanner pa(aware), pi(ignoring);
  const auto ra = pa.plan(Vec2(1.0, 1.0), Vec2(4.0, 5.0));
  const auto ri = pi.plan(Vec2(1.0, 1.0), Vec2(4.0, 5.0));
  ASSERT_EQ(ri.status, core::PlanStatus::Reached);
  EXPECT_TRUE(passes_door(ri));
  EXPECT_LT(ri.length_m, ra.length_m) << "ignoring r_s gives the geometrically shortest path";
  // ... which passes closer to an obstacle than the aware path does.
  double min_i = 1e9, min_a = 1e9;
  for (const auto& q : ri.points) min_i = std::min(min_i, m.d_obs(q));
  for (const auto& q : ra.points) min_a = std::min(min_a, m.d_obs(q));
  EXPECT_LT(min_i, 0.2);
  EXPECT_GE(min_a, 0.35 - 1e-9);
}

TEST(DoorRoom, UnreachableTargetIsRedefinedAsTheReachableNodeOfLeastH) {
  // Fig. 4 right: 51 x 51 grid, target enclosed by a box. The thesis's A* explores every
  // reachable node to find out; ours knows it from the connected components and plans to
  // x_{h,min} directly, with the same x_{h,min}.
  const core::Bounds b{{0, 0}, {5, 5}};
  const auto m = core::ObstacleMap::from_segments(
      {{{3.5, 3.5}, {4.5, 3.5}}, {{4.5, 3.5}, {4.5, 4.5}}, {{4.5, 4.5}, {3.5, 4.5}}, {{3.5, 4.5}, {3.5, 3.5}}}, b, 0.1,
      true);
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  core::AStarPlanner p(wg);
  core::AStarOptions opt;
  const auto r = p.plan(Vec2(0.5, 0.5), Vec2(4.0, 4.0), opt);
  ASSERT_EQ(r.status, core::PlanStatus::TargetRedefined);
  // Reference: least h over the nodes reachable from the start (outside the box), by brute force.
  std::size_t reachable = 0;
  double best_h = 1e9;
  for (int j = 0; j < 51; ++j) {
    for (int i = 0; i < 51; ++i) {
      const bool inside = i > 35 && i < 45 && j > 35 && j < 45;
      if (!wg.traversable(j * 51 + i) || inside) continue;
      ++reachable;
      best_h = std::min(best_h, p.h(core::Cell{i, j}, core::Cell{40, 40}, opt.chi));
    }
  }
  EXPECT_NEAR(p.h(r.target, core::Cell{40, 40}, opt.chi), best_h, 1e-12);
  EXPECT_EQ(r.cells.back(), r.target);
  const Vec2 end = r.points.back();
  EXPECT_LT(m.d_obs(end), 0.2) << "next to the box";
  EXPECT_LT((end - Vec2(4.0, 4.0)).norm(), 0.75);
  // On uniform weights the direct search for x_{h,min} is short; with eq. (2) weights the
  // nodes next to the box cost 100 to enter, so A* still explores most of the cheap grid.
  const core::WeightGrid uniform(m, core::TravelWeightParams{}, core::RsMode::IgnoringRs);
  core::AStarPlanner pu(uniform);
  const auto ru = pu.plan(Vec2(0.5, 0.5), Vec2(4.0, 4.0), opt);
  ASSERT_EQ(ru.status, core::PlanStatus::TargetRedefined);
  EXPECT_LT(ru.expansions, reachable / 4) << "no exhaustive search";
  // With corner cutting (no component shortcut) the thesis's exhaustive search finds the same h.
  opt.allow_corner_cutting = true;
  const auto rc = p.plan(Vec2(0.5, 0.5), Vec2(4.0, 4.0), opt);
  ASSERT_EQ(rc.status, core::PlanStatus::TargetRedefined);
  EXPECT_NEAR(p.h(rc.target, core::Cell{40, 40}, opt.chi), best_h, 1e-12);
  EXPECT_GE(rc.expansions, reachable - 4 * 9) << "the whole reachable grid explored";
}

TEST(DoorRoom, ParametersOutsideTheirRangesAreRejectedByName) {
  auto expect_param = [](auto fn, const std::string& name) {
    try {
      fn();
      ADD_FAILURE() << "no error for " << name;
    } catch (const core::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
    }
  };
  const auto m = door_room();
  core::TravelWeightParams bad;
  bad.alpha = 120;
  expect_param([&] { core::WeightGrid(m, bad, core::RsMode::AwareOfLimits); }, "alpha");
  bad = {};
  bad.beta = 60;  // > 99 - alpha = 50
  expect_param([&] { core::WeightGrid(m, bad, core::RsMode::AwareOfLimits); }, "beta");
  bad = {};
  bad.beta = 0.5;
  expect_param([&] { core::WeightGrid(m, bad, core::RsMode::AwareOfLimits); }, "beta");
  bad = {};
  bad.r_o = 0.2;
  expect_param([&] { core::WeightGrid(m, bad, core::RsMode::AwareOfLimits); }, "r_o");
  expect_param([&] { core::WeightGrid(m, core::TravelWeightParams{}, core::RsMode::InfluencedByRs, 0.9); }, "r_s");
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits);
  core::AStarPlanner p(wg);
  core::AStarOptions o;
  o.chi = 1.5;
  expect_param([&] { p.plan(Vec2(1, 1), Vec2(4, 5), o); }, "chi");
  expect_param([] { core::rs_mode_from_string("sometimes"); }, "rs_mode");
}

TEST(TravelWeight, Equation2) {
  core::TravelWeightParams p;  // r_i 0.31, r_o 0.62, alpha 49, beta 50
  EXPECT_DOUBLE_EQ(core::travel_weight(0.7, p), 1.0);
  EXPECT_DOUBLE_EQ(core::travel_weight(0.62, p), 50.0);  // d_obs = r_o: not "> r_o"
  EXPECT_NEAR(core::travel_weight(0.465, p), 50.0 + 49.0 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(core::travel_weight(0.31, p), 100.0);
  EXPECT_DOUBLE_EQ(core::travel_weight(0.0, p), 100.0);
}

namespace {
core::ObstacleMap gap_room(double gap, double res = 0.05) {
  core::Bounds b{{0, 0}, {5, 6}};
  return core::ObstacleMap::from_segments({{{0, 3}, {2.5 - gap / 2, 3}}, {{2.5 + gap / 2, 3}, {5, 3}}}, b, res, true);
}
}  // namespace

TEST(HardClearance, AGapNarrowerThanTwiceTheHardClearanceIsAWallInEveryMode) {
  // 0.50 m: narrower than the 0.52 m UAV and than 2 x 0.31 m. Before the hard clearance the
  // planner blocked only nodes within 3.5 cm of a wall and planned through it.
  const auto m = gap_room(0.50);
  for (const auto mode : {core::RsMode::AwareOfLimits, core::RsMode::IgnoringRs, core::RsMode::InfluencedByRs}) {
    const core::WeightGrid wg(m, core::TravelWeightParams{}, mode, 0.31, false, 0.31);
    core::AStarPlanner p(wg);
    core::AStarOptions o;
    o.redefined_clearance = 0.62;
    const auto r = p.plan(Vec2(2.5, 1.2), Vec2(2.5, 4.8), o);
    EXPECT_EQ(r.status, core::PlanStatus::TargetRedefined) << core::to_string(mode);
    EXPECT_FALSE(passes_door(r)) << core::to_string(mode);
    const Vec2 end = r.points.back();
    EXPECT_GE(m.d_obs(end), 0.62) << "the redefined target is a point the UAV can hold";
    EXPECT_NEAR(end.x(), 2.5, 0.051);
    // The closest grid row at least r_o from the gap's ends (2.25, 3) and (2.75, 3):
    // sqrt(0.25^2 + (3 - y)^2) >= 0.62 for y <= 2.433, so y = 2.40.
    EXPECT_NEAR(end.y(), 2.40, 0.001);
    if (mode == core::RsMode::InfluencedByRs) continue;  // r_s = 0.31 blocks the gap there anyway
    const core::WeightGrid loose(m, core::TravelWeightParams{}, mode, 0.31);
    core::AStarPlanner q(loose);
    EXPECT_EQ(q.plan(Vec2(2.5, 1.2), Vec2(2.5, 4.8)).status, core::PlanStatus::Reached)
        << core::to_string(mode) << ": without the hard clearance the gap was planned through (the defect)";
  }
}

TEST(HardClearance, TheThesisDoorStillGetsAPathThroughItsCentre) {
  const auto m = gap_room(0.70);
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits, 0.0, false, 0.31);
  core::AStarPlanner p(wg);
  const auto r = p.plan(Vec2(2.5, 1.2), Vec2(2.5, 4.8));
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  EXPECT_TRUE(passes_door(r));
  for (const auto& q : r.points) EXPECT_GE(m.d_obs(q), 0.31 - 1e-9) << q.transpose();
}

TEST(HardClearance, AStartInsideTheBandPlansFromTheNearestTraversableNode) {
  const auto m = gap_room(0.70);
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits, 0.0, false, 0.31);
  core::AStarPlanner p(wg);
  const auto r = p.plan(Vec2(1.0, 2.75), Vec2(4.0, 1.0));  // 0.25 m from the wall: pushed by the disturbance
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  EXPECT_GE(m.d_obs(r.points.front()), 0.31);
  EXPECT_LT((r.points.front() - Vec2(1.0, 2.75)).norm(), 0.1);
}

// A target outside a closed 1 m box, planned from inside it: no node of the box has r_o (0.62 m)
// of clearance, so the target cannot be redefined to a point the UAV holds with r_o; it is the
// node of most clearance near the closest one (the box's middle, 0.5 m from every wall), not
// the closest node itself (the corner towards the target, 0.35 m from two walls: held there
// under disturbance, 46 of 50 trials crashed). Mutation checked: the closest node alone (the
// earlier rule) ends 0.35 m from two walls and fails this.
TEST(HardClearance, ATargetOutsideAClosedBoxIsRedefinedToTheBoxsPointOfMostClearance) {
  const core::Bounds b{{0, 0}, {5, 5}};
  const auto m = core::ObstacleMap::from_segments(
      {{{2, 2}, {3, 2}}, {{3, 2}, {3, 3}}, {{3, 3}, {2, 3}}, {{2, 3}, {2, 2}}}, b, 0.05, true);
  const core::WeightGrid wg(m, core::TravelWeightParams{}, core::RsMode::AwareOfLimits, 0.62, false, 0.31);
  core::AStarPlanner p(wg);
  core::AStarOptions o;
  o.redefined_clearance = 0.62;
  for (const Vec2& target : {Vec2(4.5, 4.5), Vec2(2.5, 0.5), Vec2(0.5, 2.7)}) {
    const auto r = p.plan(Vec2(2.45, 2.55), target, o);
    ASSERT_EQ(r.status, core::PlanStatus::TargetRedefined);
    const Vec2 end = r.points.back();
    EXPECT_GE(m.d_obs(end), 0.5 - 1e-9) << "target " << target.transpose() << ": held at " << end.transpose();
    EXPECT_NEAR(end.x(), 2.5, 1e-9);
    EXPECT_NEAR(end.y(), 2.5, 1e-9);
  }
  // Where some node has r_o of clearance the rule is unchanged: the closest such node.
  const auto r = p.plan(Vec2(1.0, 1.0), Vec2(2.5, 2.5), o);
  ASSERT_EQ(r.status, core::PlanStatus::TargetRedefined);
  EXPECT_GE(m.d_obs(r.points.back()), 0.62);
}

// Another UAV as an obstacle (ObstacleMap::with_discs): outside the circumscribed octagon d_obs
// is at most the distance to the disc and at least that to the octagon (8 % wider); inside the
// disc no point is farther than 0.28 r from an obstacle, so none is traversable. Checked on a
// grid of points around a disc of the UAV's radius in the door room.
TEST(WithDiscs, AnotherUavIsADiscNoPointInsideOfWhichIsTraversable) {
  using namespace bilateral::core;
  const ObstacleMap room = ObstacleMap::from_segments({{{0.0, 3.0}, {2.15, 3.0}}, {{2.85, 3.0}, {5.0, 3.0}}},
                                                      Bounds{{0, 0}, {5, 6}}, 0.05, true);
  const Vec2 c(2.0, 1.5);
  const double r = 0.26, r_octagon = r / std::cos(3.14159265358979 / 8);
  const ObstacleMap with = room.with_discs({{c, r}});
  int inside = 0, outside = 0;
  for (double x = 1.0; x <= 3.0; x += 0.013)
    for (double y = 0.5; y <= 2.5; y += 0.013) {
      const Vec2 p(x, y);
      const double d = with.d_obs(p);
      if ((p - c).norm() < r) {
        ++inside;
        EXPECT_LE(d, 0.28 * r) << "inside at (" << x << ", " << y << ")";
      } else if ((p - c).norm() > r_octagon) {
        ++outside;
        EXPECT_LE(d, std::min(room.d_obs(p), (p - c).norm() - r) + 1e-9);
        EXPECT_GE(d, std::min(room.d_obs(p), (p - c).norm() - r_octagon) - 1e-9);
      }
    }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 10000);
  EXPECT_DOUBLE_EQ(room.with_discs({}).d_obs({2.0, 1.5}), room.d_obs({2.0, 1.5}));
}
