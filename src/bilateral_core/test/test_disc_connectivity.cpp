// The referee's reachability from the geometry alone: a door in a wall is passable for a disc of
// radius 0.31 m exactly when it is wider than 2 x 0.31 m (within the lattice's 5 mm), wherever
// the door and the wall sit relative to the planner's 5 cm grid; the answer comes from the
// segments, not from the planner (which, off its grid, misses doors a few centimetres wider
// than the limit). Mutation checked: on a 5 cm lattice (the planner's spacing) the 0.63 and
// 0.64 m doors are missed at some of these placements.
#include <gtest/gtest.h>

#include <vector>

#include "bilateral_core/disc_connectivity.hpp"

namespace core = bilateral::core;
using core::Vec2;

namespace {
// A 5 x 6 m room, a wall across it at y = wall_y with a door of width w centred at x = cx.
core::ObstacleMap door_room(double w, double cx, double wall_y) {
  return core::ObstacleMap::from_segments({{{0, wall_y}, {cx - w / 2, wall_y}}, {{cx + w / 2, wall_y}, {5, wall_y}}},
                                          core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
}
}  // namespace

TEST(DiscConnectivity, ADoorIsPassableExactlyWhenWiderThanTwiceTheClearanceOnAndOffTheGrid) {
  struct Placement {
    double cx, wall_y;
  };
  std::vector<Placement> placements;  // on the 5 cm grid, then shifted by 7.1 mm and 4.3 mm steps
  for (int k = 0; k < 7; ++k) placements.push_back({2.5 + 0.0071 * k, 3.0 + 0.0043 * k});
  for (const Placement& at : placements) {
    for (double w : {0.58, 0.60, 0.61, 0.615}) {
      core::DiscConnectivity c(door_room(w, at.cx, at.wall_y), 0.31);
      EXPECT_FALSE(c.connected({2.5, 1.5}, {2.5, 4.5}))
          << "a " << w << " m door at (" << at.cx << ", " << at.wall_y << ")";
    }
    for (double w : {0.63, 0.64, 0.66, 0.70}) {
      core::DiscConnectivity c(door_room(w, at.cx, at.wall_y), 0.31);
      EXPECT_TRUE(c.connected({2.5, 1.5}, {2.5, 4.5}))
          << "a " << w << " m door at (" << at.cx << ", " << at.wall_y << ")";
      EXPECT_TRUE(c.connected({0.5, 0.5}, {4.5, 5.5})) << "corner to corner, through it";
    }
  }
}

TEST(DiscConnectivity, OnlyFreePointsAreConnectedAndAClosedBoxIsClosed) {
  const auto box =
      core::ObstacleMap::from_segments({{{1, 1}, {3, 1}}, {{3, 1}, {3, 3}}, {{3, 3}, {1, 3}}, {{1, 3}, {1, 1}}},
                                       core::Bounds{{0, 0}, {5, 5}}, 0.05, true);
  core::DiscConnectivity c(box, 0.31);
  EXPECT_TRUE(c.connected({2, 2}, {2.2, 1.8})) << "inside the box";
  EXPECT_FALSE(c.connected({2, 2}, {4.5, 4.5})) << "out of a closed box";
  EXPECT_FALSE(c.connected({2, 1.2}, {2, 2})) << "a start within the clearance of a wall";
  EXPECT_TRUE(c.connected({4.5, 0.5}, {0.5, 4.5})) << "around the box";
  EXPECT_EQ(core::DiscConnectivity::shared(box, 0.31).get(), core::DiscConnectivity::shared(box, 0.31).get())
      << "one per map and clearance";
}
