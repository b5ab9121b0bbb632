// Line of sight (Algorithm 1), the R_max limit, single and double relocation (Fig. 6),
// target reached and no-progress help requests, on small geometries with injected time.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bilateral_core/errors.hpp"
#include "bilateral_core/setpoint_selector.hpp"

namespace core = bilateral::core;
const core::RsLimits kLimits{0.31, 0.62};  // the experiment's r_i, r_o
using core::Vec2;

namespace {
core::ObstacleMap open_room() {
  return core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {10, 10}}, 0.1, true);
}
// An L-shaped path around the corner of a wall block; wall along x = 5 from y = 0 to 5.
core::ObstacleMap wall_room() {
  return core::ObstacleMap::from_segments({{{5, 0}, {5, 5}}}, core::Bounds{{0, 0}, {10, 10}}, 0.1, true);
}
std::vector<Vec2> line(Vec2 a, Vec2 b, int n) {
  std::vector<Vec2> out;
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return out;
}
}  // namespace

TEST(SetpointSelector, LineOfSightPicksTheFurthestVisiblePoint) {
  const auto map = wall_room();
  core::SetpointSelector sel(map, {}, 0.5, kLimits);
  // Path up along x = 4, over the wall's end at (5, 6), down along x = 6.
  std::vector<Vec2> path = line(Vec2(4, 1), Vec2(4, 6), 50);
  auto over = line(Vec2(4, 6), Vec2(6, 6), 20);
  path.insert(path.end(), over.begin() + 1, over.end());
  auto down = line(Vec2(6, 6), Vec2(6, 1), 50);
  path.insert(path.end(), down.begin() + 1, down.end());
  sel.set_path(path, 0.0);
  const auto idx = sel.line_of_sight(Vec2(4, 1));
  ASSERT_TRUE(idx.has_value());
  const Vec2 x_p = path[*idx];
  // Furthest point whose segment from (4, 1) keeps 0.5 m from the wall end (5, 5).
  EXPECT_GT(map.d_obs(Vec2(4, 1), x_p), 0.5);
  ASSERT_LT(*idx + 1, path.size());
  EXPECT_LE(map.d_obs(Vec2(4, 1), path[*idx + 1]), 0.5);
  // The visible part of the path goes beyond the straight leg: x_p is on the top or right leg.
  EXPECT_GT(x_p.y(), 5.4);
}

TEST(SetpointSelector, RMaxLimitPlacesTheSetpointOnTheSegmentAtRMax) {
  bool limited = false;
  const Vec2 x_c(1, 1), x_p(4, 5);  // |x_p - x_c| = 5
  const Vec2 x_sp = core::SetpointSelector::limit_r_max(x_c, x_p, 0.5, &limited);
  EXPECT_TRUE(limited);
  EXPECT_NEAR((x_sp - x_c).norm(), 0.5, 1e-12);
  EXPECT_NEAR(x_sp.x(), 1.3, 1e-12);  // x_c + (x_p - x_c) * R_max / |x_p - x_c|: not x_p * R_max / |...|
  EXPECT_NEAR(x_sp.y(), 1.4, 1e-12);
  const Vec2 near = core::SetpointSelector::limit_r_max(x_c, Vec2(1.3, 1.4), 0.5, &limited);
  EXPECT_FALSE(limited);
  EXPECT_EQ(near, Vec2(1.3, 1.4));
}

TEST(SetpointSelector, SingleRelocationMovesXcOntoTheBorder) {
  const auto map = wall_room();
  core::SetpointSelectorParams p;
  core::SetpointSelector sel(map, p, 0.5, kLimits);
  const auto [x, steps] = sel.relocate(Vec2(4.8, 2.0));  // 0.2 m from the wall x = 5
  EXPECT_EQ(steps, 1);
  EXPECT_NEAR(x.x(), 5.0 - 0.5 - p.relocation_margin, 1e-12);
  EXPECT_NEAR(x.y(), 2.0, 1e-12);
  EXPECT_GE(map.d_obs(x), 0.5);
}

TEST(SetpointSelector, DoubleRelocationInACorner) {
  // Corner of the room at (0, 0): 0.2 m from both walls.
  const auto map = open_room();
  core::SetpointSelectorParams p;
  core::SetpointSelector sel(map, p, 0.5, kLimits);
  const auto [x, steps] = sel.relocate(Vec2(0.2, 0.3));
  EXPECT_GE(steps, 2);
  EXPECT_GE(map.d_obs(x), 0.5);
  EXPECT_NEAR(x.x(), 0.5 + p.relocation_margin, 1e-9);
  EXPECT_NEAR(x.y(), 0.5 + p.relocation_margin, 1e-9);
  const auto out = [&] {
    sel.set_path(line(Vec2(1, 1), Vec2(5, 5), 40), 0.0);
    return sel.update(Vec2(0.2, 0.3), 0.0);
  }();
  EXPECT_TRUE(out.relocated);
  EXPECT_TRUE(out.double_relocated);
  EXPECT_TRUE(out.breach);
  EXPECT_EQ(out.x_c, x);
  EXPECT_NEAR((out.x_sp - out.x_c).norm(), p.r_max, 1e-9) << "R_max from the relocated x_c";
}

TEST(SetpointSelector, ReachesTheTargetAndReportsItOnce) {
  const auto map = open_room();
  core::SetpointSelectorParams p;
  p.r_max = 0.5;
  core::SetpointSelector sel(map, p, 0.5, kLimits);
  sel.set_path(line(Vec2(2, 2), Vec2(6, 2), 40), 0.0);
  auto out = sel.update(Vec2(2, 2), 0.0);
  EXPECT_FALSE(out.target_reached);
  EXPECT_TRUE(out.r_max_limited);
  EXPECT_NEAR(out.x_sp.x(), 2.5, 1e-12);
  EXPECT_EQ(out.path_index, 40u);  // open room: the whole path is visible
  out = sel.update(Vec2(5.95, 2.0), 1.0);
  EXPECT_TRUE(out.target_reached);
  sel.update(Vec2(5.96, 2.0), 1.1);
  const auto ev = sel.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].type, core::SelectorEventType::TargetReached);
}

TEST(SetpointSelector, BlockedInFrontOfANarrowDoorRequestsHelpRepeatedlyUntilRsIsLowered) {
  // Wall along y = 3 with a 0.7 m opening centred at x = 2.5; path straight through it.
  const auto map = core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}},
                                                    core::Bounds{{0, 0}, {5, 6}}, 0.1, true);
  core::SetpointSelectorParams p;  // blocked after 2 s, repeated every 3 s
  core::SetpointSelector sel(map, p, 0.62, kLimits);
  sel.set_path(line(Vec2(2.5, 1.0), Vec2(2.5, 5.0), 40), 0.0);
  // The UAV sits where the setpoint holds it: in front of the door, x_p stuck before it.
  Vec2 x_c(2.5, 1.0);
  std::vector<core::SelectorEvent> events;
  for (int k = 0; k <= 500; ++k) {  // 10 s at 50 Hz; the UAV moves to its setpoint each tick
    const double t = k * 0.02;
    const auto out = sel.update(x_c, t);
    x_c += (out.x_sp - x_c) * 0.1;
    auto ev = sel.take_events();
    events.insert(events.end(), ev.begin(), ev.end());
  }
  // It stops where the line of sight ends: the last path point 0.62 m from the wall ends.
  EXPECT_LT(x_c.y(), 2.45) << "it must not enter the door at r_s = 0.62";
  EXPECT_GT(map.d_obs(x_c), 0.62 - 0.01);
  std::vector<double> help_times;
  for (const auto& e : events)
    if (e.type == core::SelectorEventType::HelpRequested) help_times.push_back(e.t);
  ASSERT_GE(help_times.size(), 2u);
  EXPECT_NEAR(help_times[1] - help_times[0], 3.0, 0.021);
  // Lower r_s below the door's half-width (0.35): progress resumes, the help is cleared.
  sel.set_r_s(0.338, 10.0);
  bool cleared = false, reached = false;
  for (int k = 0; k <= 1000 && !reached; ++k) {
    const double t = 10.0 + k * 0.02;
    const auto out = sel.update(x_c, t);
    x_c += (out.x_sp - x_c) * 0.1;
    for (const auto& e : sel.take_events()) {
      cleared = cleared || e.type == core::SelectorEventType::HelpCleared;
      reached = reached || e.type == core::SelectorEventType::TargetReached;
    }
    EXPECT_GT(map.d_obs(x_c), 0.33);
  }
  EXPECT_TRUE(cleared);
  EXPECT_TRUE(reached);
}

// One help episode per blocked passage: hover drift of +-0.08 m around the waiting point, a
// re-plan of the same path (as the `influenced` planner does on every r_s step) and lowering r_s
// one level above what the door needs leave the request in force; it is withdrawn only once the
// UAV moved on through the door. Mutation checked: withdrawing on any 5 cm gain in the remaining
// way (the previous rule) withdraws and re-raises it under this drift.
TEST(SetpointSelector, AHelpRequestStaysThroughHoverDriftReplansAndRsStepsUntilTheUavMovesOn) {
  const auto map = core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}},
                                                    core::Bounds{{0, 0}, {5, 6}}, 0.1, true);
  core::SetpointSelectorParams p;
  core::SetpointSelector sel(map, p, 0.62, kLimits);
  const auto path = line(Vec2(2.5, 1.0), Vec2(2.5, 5.0), 40);
  sel.set_path(path, 0.0);
  Vec2 x_c(2.5, 1.0);
  int requested = 0, cleared = 0;
  auto count = [&] {
    for (const auto& e : sel.take_events()) {
      if (e.type == core::SelectorEventType::HelpRequested && e.repeat == 0) ++requested;
      if (e.type == core::SelectorEventType::HelpCleared) ++cleared;
    }
  };
  for (int k = 0; k <= 1000; ++k) {  // 20 s waiting, drifting about the point the setpoint holds
    const double t = k * 0.02;
    const auto out = sel.update(x_c + Vec2(0.08 * std::sin(1.3 * t), 0.08 * std::sin(0.7 * t + 1)), t);
    x_c += (out.x_sp - x_c) * 0.1;
    if (k == 300) sel.set_path(path, t);  // a re-plan of the same way
    if (k == 500) sel.set_r_s(0.45, t);   // r_s lowered, not yet enough for the 0.7 m door
    if (k == 700) sel.set_r_s(0.40, t);
    count();
  }
  EXPECT_EQ(requested, 1) << "one episode";
  EXPECT_EQ(cleared, 0) << "not withdrawn while still waiting";
  sel.set_r_s(0.338, 20.0);  // enough: it flies through
  bool reached = false;
  for (int k = 0; k <= 1500 && !reached; ++k) {
    const double t = 20.0 + k * 0.02;
    const auto out = sel.update(x_c, t);
    x_c += (out.x_sp - x_c) * 0.1;
    for (const auto& e : sel.take_events()) {
      if (e.type == core::SelectorEventType::HelpCleared) ++cleared;
      if (e.type == core::SelectorEventType::HelpRequested && e.repeat == 0) ++requested;
      reached = reached || e.type == core::SelectorEventType::TargetReached;
    }
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(cleared, 1) << "withdrawn once it moved on";
  EXPECT_EQ(requested, 1);
}

// Holding a reached target asks for nothing, however the UAV drifts about it.
// A fleet (the three-UAV graze traced in docs/performance.md): this UAV has arrived, within the
// target tolerance, and another UAV has stopped beside its exact goal (its disc of 0.26 m, in
// the map). Going on to the goal would push into it: the selector holds where the UAV is; with
// the way to the goal clear by r_i it holds the goal as before.
TEST(SetpointSelector, AnArrivedUavHoldsShortOfAGoalAnotherUavStandsBeside) {
  const auto room = open_room();
  const Vec2 goal(6, 2), arrived(5.9, 2.0);
  const auto beside = room.with_discs({{Vec2(6.5, 2.0), 0.26}});  // 0.24 m from the goal
  core::SetpointSelectorParams p;
  p.target_tolerance = 0.15;
  for (const bool other_there : {false, true}) {
    const core::ObstacleMap& map = other_there ? beside : room;
    core::SetpointSelector sel(map, p, 0.31, kLimits);
    sel.set_path(line(Vec2(2, 2), goal, 40), 0.0);
    const auto out = sel.update(arrived, 1.0);
    ASSERT_TRUE(out.target_reached);
    if (other_there) {
      EXPECT_NEAR((out.x_sp - arrived).norm(), 0.0, 1e-9) << "held where it arrived, not pushed into the other";
    } else {
      EXPECT_NEAR((out.x_sp - goal).norm(), 0.0, 1e-9) << "the goal held, as for one UAV";
    }
  }
}

TEST(SetpointSelector, HoldingAReachedTargetNeverAsksForHelp) {
  const auto map = open_room();
  core::SetpointSelectorParams p;
  core::SetpointSelector sel(map, p, 0.62, kLimits);
  sel.set_path(line(Vec2(2, 2), Vec2(4, 2), 20), 0.0);
  sel.update(Vec2(4, 2), 0.0);  // reached
  int help = 0;
  for (int k = 1; k <= 3000; ++k) {  // 60 s drifting 0.05-0.25 m about the target
    const double t = k * 0.02;
    const double a = 0.15 + 0.1 * std::sin(0.3 * t);
    sel.update(Vec2(4 + a * std::cos(0.9 * t), 2 + a * std::sin(1.1 * t)), t);
    for (const auto& e : sel.take_events()) help += e.type == core::SelectorEventType::HelpRequested;
  }
  EXPECT_EQ(help, 0);
}

TEST(SetpointSelector, NoPathMeansHoldingThePositionWhereItBegan) {
  const auto map = open_room();
  core::SetpointSelector sel(map, {}, 0.5, kLimits);
  auto out = sel.update(Vec2(3, 3), 0.0);
  EXPECT_TRUE(out.hover);
  EXPECT_EQ(out.x_sp, Vec2(3, 3));
  out = sel.update(Vec2(3.2, 3.1), 0.5);  // drifted: the setpoint stays
  EXPECT_EQ(out.x_sp, Vec2(3, 3));
  sel.set_path(line(Vec2(3, 3), Vec2(5, 3), 10), 1.0);
  sel.set_path({}, 2.0);  // path withdrawn: hold where it is now
  out = sel.update(Vec2(4, 3), 2.0);
  EXPECT_EQ(out.x_sp, Vec2(4, 3));
}

TEST(SetpointSelector, RefusesAnRsOutsideItsLimitsAndKeepsTheLastValidOne) {
  // A foreign participant's r_s = 0.05 m would drive the executor to a 5 cm band, below the
  // UAV's 0.26 m radius: it must never reach the executor.
  const auto map = wall_room();
  core::SetpointSelector sel(map, {}, 0.62, kLimits);
  EXPECT_TRUE(sel.set_r_s(0.338, 1.0));
  EXPECT_FALSE(sel.set_r_s(0.05, 2.0));
  EXPECT_DOUBLE_EQ(sel.r_s(), 0.338);
  EXPECT_NE(sel.last_refusal().find("outside [r_i, r_o]"), std::string::npos) << sel.last_refusal();
  EXPECT_FALSE(sel.set_r_s(0.9, 3.0));
  EXPECT_FALSE(sel.set_r_s(std::nan(""), 4.0));
  EXPECT_FALSE(sel.set_r_s(std::numeric_limits<double>::infinity(), 5.0));
  EXPECT_DOUBLE_EQ(sel.r_s(), 0.338);
  EXPECT_TRUE(sel.set_r_s(0.31, 6.0)) << "the limits themselves are valid";
  EXPECT_THROW(core::SetpointSelector(map, {}, 0.2, kLimits), core::ParameterError) << "nor is it a valid start";
}

// In a space narrower than 2 r_s (a 1 m corridor at r_s = r_o = 0.62 m) no point is r_s from
// both walls: relocation (Fig. 6) pushed x_c to r_s from one wall, 0.375 m from the other, and
// the UAV held there before its first target (at intensity 4, 21 of 100 trials crashed within
// 3 s). The hold point is now the corridor's middle, wherever in the corridor the UAV is.
// Mutation checked: without the fallback to the point of most clearance the hold point is
// 0.375 m from a wall and this fails.
TEST(SetpointSelector, InASpaceNarrowerThanTwiceRsTheHoldPointIsItsMiddle) {
  const auto corridor = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {8, 1}}, 0.05, true);
  for (const double y : {0.5, 0.45, 0.62, 0.3}) {
    core::SetpointSelector sel(corridor, {}, 0.62, kLimits);
    const auto out = sel.update(Vec2(3, y), 0.0);
    EXPECT_TRUE(out.hover);
    EXPECT_NEAR(out.x_sp.y(), 0.5, 0.002) << "from y = " << y;
    EXPECT_NEAR(out.x_sp.x(), 3.0, 0.002) << "along the corridor it stays";
    EXPECT_GE(corridor.d_obs(out.x_sp), 0.498);
  }
  // At the corridor's closed end, from the corner (two walls equally near): the climb follows
  // their bisector out to the middle, not stopping in the corner (0.30 m from two walls).
  // Mutation checked: without the bisector step the climb stalls there and the pushes' point,
  // 0.375 m from two walls, is held.
  const auto closed_end = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {8, 1}}, 0.05, true);
  for (const Vec2& corner : {Vec2(0.3, 0.3), Vec2(0.31, 0.29), Vec2(0.27, 0.7)}) {
    core::SetpointSelector sel(closed_end, {}, 0.62, kLimits);
    const auto out = sel.update(corner, 0.0);
    EXPECT_GE(closed_end.d_obs(out.x_sp), 0.49) << "from " << corner.transpose() << ": " << out.x_sp.transpose();
  }
  // Where the space allows r_s, Fig. 6 is unchanged: onto the r_s border.
  const auto room = open_room();
  core::SetpointSelector sel(room, {}, 0.62, kLimits);
  const auto [x, steps] = sel.relocate(Vec2(0.4, 5));
  EXPECT_EQ(steps, 1);
  EXPECT_NEAR(x.x(), 0.625, 1e-9);
}
