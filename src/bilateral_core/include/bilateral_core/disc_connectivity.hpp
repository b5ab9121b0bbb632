// Whether a disc can get from one point to another among the obstacles, decided from the map's
// geometry alone, not by the planner: the referee's test of "is there a corridor of width
// 2 clearance" (a door the planner misjudges is then caught, not repeated). A flood fill over a
// square lattice of spacing h, offset from the planning grid, whose every edge is checked along
// its whole length (core::first_contact), so every corridor it finds is one; and it finds every
// corridor wider than 2 clearance + h (a lattice row then lies inside it). On segment maps d_obs
// is exact; on raster maps it is theirs.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/obstacle_map.hpp"

namespace bilateral::core {

class DiscConnectivity {
 public:
  /// Labels the lattice once. spacing: h, metres; at most max_nodes lattice nodes (h grows to fit).
  DiscConnectivity(const ObstacleMap& map, double clearance, double spacing = 0.005, std::size_t max_nodes = 4000000);

  /// A disc of the clearance's radius, centred at a, can move to b without touching an obstacle.
  bool connected(const Vec2& a, const Vec2& b) const;
  double spacing() const { return h_; }
  double clearance() const { return c_; }

  /// One per (map, clearance, spacing) for the whole process, built on first use (thread-safe):
  /// every trial of a Monte Carlo run asks the same map.
  static std::shared_ptr<const DiscConnectivity> shared(const ObstacleMap& map, double clearance,
                                                        double spacing = 0.005);

 private:
  int label_near(const Vec2& p) const;  // the component of a free lattice node p can reach straight, or -1
  ObstacleMap map_;                     // its own copy: a shared one outlives the scenario that asked first
  double c_, h_;
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<int32_t> label_;  // -1: not free; else the component
};

}  // namespace bilateral::core
