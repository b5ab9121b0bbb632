// Travel weight w(x), eq. (2) of the paper, and the static per-node table the planner uses
// (the thesis's lookup table M(X, n), section 3.3.1 "Optimization", without list searches).
#pragma once
#include <cstdint>
#include <vector>

#include "bilateral_core/node_array.hpp"
#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::core {

// Eq. (2)'s constants (path_generator's table; param_decl.hpp). beta is also at most 99 - alpha.
namespace weight_decl {
inline constexpr ParamDecl alpha =
    real_param("alpha", 49, 0, 99, "", "eq. (2) scale factor: centres paths between obstacles");
inline constexpr ParamDecl beta =
    real_param("beta", 50, 1, 99, "", "eq. (2) offset, at most 99 - alpha: prefers detours away from obstacles");
}  // namespace weight_decl

struct TravelWeightParams {
  double r_i = experiment_decl::r_i.default_value;  // lowest assignable safety distance, metres
  double r_o = experiment_decl::r_o.default_value;  // highest assignable safety distance, metres
  double alpha = weight_decl::alpha.default_value;  // scale factor
  double beta = weight_decl::beta.default_value;    // weight offset
  /// Throws ParameterError naming the first parameter outside its range.
  void validate() const;
};

/// Eq. (2): w = 1 if d_obs > r_o; beta + alpha (r_o - d_obs) / (r_o - r_i) if d_obs > r_i; else 100.
double travel_weight(double d_obs, const TravelWeightParams& p);

/// How r_s acts on the planner (paper Fig. 7).
enum class RsMode {
  InfluencedByRs,  // nodes with d_obs <= r_s are not traversable: the path ends at min h(X)
  AwareOfLimits,   // default: weights of eq. (2) from r_i and r_o; r_s is the executor's business
  IgnoringRs,      // uniform weights: the shortest path, hugging obstacles
};
const char* to_string(RsMode m);
RsMode rs_mode_from_string(const std::string& s);  // "influenced", "aware", "ignoring"

/// Planning grid X: node (i, j) at origin + (i, j) * resolution.
struct Grid {
  int nx = 0;
  int ny = 0;
  double resolution = 0.1;
  Vec2 origin{0, 0};
  Vec2 point(int i, int j) const { return origin + Vec2(i, j) * resolution; }
  /// Nearest node to p (clamped into the grid).
  std::pair<int, int> nearest(const Vec2& p) const;
  int index(int i, int j) const { return j * nx + i; }
};

/// The grid of a map: segment maps put nodes on the bounds at the map resolution (a 5 m room
/// at 0.1 m has 51 x 51 nodes, as Fig. 4); raster maps put one node at each cell centre.
Grid grid_for(const ObstacleMap& map);

/// Per-node d_obs, w(x) and traversability. Not traversable: inside an obstacle, i.e.
/// d_obs <= blocked_radius (for segment maps at least half a diagonal step, so that no grid edge
/// can cross a wall), or an occupied raster cell; closer than hard_clearance to an obstacle in
/// every mode (a gap narrower than 2 hard_clearance is a wall: the UAV cannot pass it); in
/// InfluencedByRs mode also d_obs <= r_s.
class WeightGrid {
 public:
  WeightGrid(const ObstacleMap& map, const TravelWeightParams& params, RsMode mode, double r_s = 0.0,
             bool uniform = false, double hard_clearance = 0.0);
  /// A uniform-cost grid (w = 1) from explicit traversability, for benchmarks and tests.
  WeightGrid(Grid grid, const std::vector<uint8_t>& traversable, std::vector<float> weights = {});

  const Grid& grid() const { return grid_; }
  float w(int idx) const { return w_[idx]; }
  bool traversable(int idx) const { return traversable_[idx] != 0; }
  float d_obs(int idx) const { return d_obs_.empty() ? 0.f : d_obs_[idx]; }
  double blocked_radius() const { return blocked_radius_; }
  double hard_clearance() const { return hard_clearance_; }
  /// A node at d_obs = d is traversable as far as clearance goes (not the raster occupancy).
  bool clear_enough(double d) const { return d > blocked_radius_ && d >= hard_clearance_; }
  const NodeVector<float>& weights() const { return w_; }
  /// InfluencedByRs grids: a new r_s (the operator's step). Only traversability depends on it
  /// (d_obs and w do not), so it is updated in place, bit for bit what a grid built at r_s holds.
  /// Returns the indices whose traversability changed (for AStarPlanner::update). Throws
  /// ParameterError for another mode or an r_s outside [r_i, r_o].
  std::vector<int32_t> set_r_s(double r_s);
  double r_s() const { return r_s_; }

 private:
  Grid grid_;
  // Per node (node_array.hpp: the memory of a new map's arrays is most of its set-up cost).
  NodeVector<float> w_;
  NodeVector<float> d_obs_;
  NodeVector<uint8_t> traversable_;
  NodeVector<uint8_t> free_but_r_s_;  // influenced mode: traversable by every rule but d_obs > r_s
  NodeVector<double> d_exact_;        // influenced mode: d_obs as compared with r_s (not rounded)
  RsMode mode_ = RsMode::AwareOfLimits;
  TravelWeightParams params_{};
  double r_s_ = 0.0;
  double blocked_radius_ = 0.0;
  double hard_clearance_ = 0.0;
};

}  // namespace bilateral::core
