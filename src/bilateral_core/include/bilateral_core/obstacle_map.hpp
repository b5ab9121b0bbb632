// The known map: obstacles as line segments (thesis 3.1) or as an occupancy raster (ROS
// map_server, Moving AI), with the exact obstacle distance d_obs used everywhere.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bilateral_core/geometry.hpp"

namespace bilateral::core {

struct Bounds {
  Vec2 min{0, 0};
  Vec2 max{0, 0};
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

/// Occupancy raster: cell (i, j) covers [origin + i*res, origin + (i+1)*res) in x and y.
struct Raster {
  int width = 0;
  int height = 0;
  double resolution = 1.0;
  Vec2 origin{0, 0};
  std::vector<uint8_t> occupied;  // row-major, j * width + i; 1 = obstacle
  bool is_occupied(int i, int j) const { return occupied[static_cast<size_t>(j) * width + i] != 0; }
};

class ObstacleMap {
 public:
  /// Segment map. When bounds_are_walls, the four room walls are obstacles too.
  static ObstacleMap from_segments(std::vector<Segment> segments, Bounds bounds, double resolution,
                                   bool bounds_are_walls);
  /// Raster map; d_obs is the exact Euclidean distance to the nearest occupied cell (as a
  /// square), computed by a distance transform over cell centres, plus the half-cell.
  static ObstacleMap from_raster(Raster raster);

  bool is_raster() const { return raster_.has_value(); }
  const std::vector<Segment>& segments() const { return segments_; }
  const std::optional<Raster>& raster() const { return raster_; }
  const Bounds& bounds() const { return bounds_; }
  /// Grid resolution the planner uses on this map, metres.
  double resolution() const { return resolution_; }

  /// d_obs(x): smallest Euclidean distance from p to an obstacle (0 inside one). Points outside
  /// the bounds of a raster map are inside an obstacle.
  double d_obs(const Vec2& p) const;
  /// d_obs at the n points (x0 + i * step, y), i = 0 .. n - 1, into out: bit for bit
  /// d_obs(Vec2(x0 + i * step, y)), computed segment by segment over chunks of the row, the
  /// segments that cannot be nearest skipped (the weight grid's loop: the 1 cm door room's grid
  /// 11.5 -> 4.7 ms).
  void d_obs_row(double x0, double step, double y, int n, double* out) const;
  /// d_obs of the segment p->q (line of sight, thesis IV-A).
  double d_obs(const Vec2& p, const Vec2& q) const;
  /// This map with a disc obstacle of radius r at each c (another UAV of a fleet: its disc at
  /// its position). Segment maps: each disc a regular octagon around it (the disc inside, at
  /// most 8 % wider) with its four diagonals, so no point inside is farther than 0.28 r from
  /// an obstacle and none of them is ever traversable; raster maps: every cell the disc reaches.
  ObstacleMap with_discs(const std::vector<std::pair<Vec2, double>>& discs) const;
  /// Nearest obstacle point to p (segment maps: exact; raster maps: nearest occupied cell point).
  Vec2 nearest_obstacle_point(const Vec2& p) const;
  /// Nearest obstacle point ignoring obstacle `skip` (index into segments()), for double
  /// relocation; returns the point and the index of its obstacle.
  std::pair<Vec2, int> nearest_obstacle(const Vec2& p, int skip = -1) const;

 private:
  std::vector<Segment> segments_;
  std::optional<Raster> raster_;
  std::vector<float> raster_dist_;  // per cell: distance from its centre to the nearest occupied cell centre
  Bounds bounds_;
  double resolution_ = 0.1;
};

}  // namespace bilateral::core
