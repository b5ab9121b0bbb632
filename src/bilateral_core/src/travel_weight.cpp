#include "bilateral_core/travel_weight.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void TravelWeightParams::validate() const {
  require(experiment_decl::r_i, r_i);
  require(experiment_decl::r_o, r_o);
  if (!(r_o > r_i)) throw ParameterError("r_o", "must be greater than r_i");
  require(weight_decl::alpha, alpha);
  require(weight_decl::beta, beta);
  if (!(beta <= 99.0 - alpha)) throw ParameterError("beta", "must be at most 99 - alpha (weights stay below 100)");
}

double travel_weight(double d_obs, const TravelWeightParams& p) {
  if (d_obs > p.r_o) return 1.0;
  if (d_obs > p.r_i) return p.beta + p.alpha * (p.r_o - d_obs) / (p.r_o - p.r_i);
  return 100.0;
}

const char* to_string(RsMode m) {
  switch (m) {
    case RsMode::InfluencedByRs:
      return "influenced";
    case RsMode::AwareOfLimits:
      return "aware";
    case RsMode::IgnoringRs:
      return "ignoring";
  }
  return "?";
}

RsMode rs_mode_from_string(const std::string& s) {
  if (s == "influenced") return RsMode::InfluencedByRs;
  if (s == "aware") return RsMode::AwareOfLimits;
  if (s == "ignoring") return RsMode::IgnoringRs;
  throw ParameterError("rs_mode", "'" + s + "' is not one of influenced, aware, ignoring");
}

std::pair<int, int> Grid::nearest(const Vec2& p) const {
  const Vec2 q = (p - origin) / resolution;
  const int i = std::clamp(static_cast<int>(std::lround(q.x())), 0, nx - 1);
  const int j = std::clamp(static_cast<int>(std::lround(q.y())), 0, ny - 1);
  return {i, j};
}

Grid grid_for(const ObstacleMap& map) {
  Grid g;
  g.resolution = map.resolution();
  if (map.is_raster()) {
    const Raster& r = *map.raster();
    g.nx = r.width;
    g.ny = r.height;
    g.origin = r.origin + Vec2(0.5, 0.5) * r.resolution;
  } else {
    const Vec2 ext = map.bounds().max - map.bounds().min;
    g.nx = static_cast<int>(std::floor(ext.x() / g.resolution + 1e-9)) + 1;
    g.ny = static_cast<int>(std::floor(ext.y() / g.resolution + 1e-9)) + 1;
    g.origin = map.bounds().min;
  }
  return g;
}

WeightGrid::WeightGrid(const ObstacleMap& map, const TravelWeightParams& params, RsMode mode, double r_s, bool uniform,
                       double hard_clearance)
    : grid_(grid_for(map)), mode_(mode), params_(params), r_s_(r_s), hard_clearance_(hard_clearance) {
  params.validate();
  require_range("hard_clearance", hard_clearance, 0.0, 100.0);
  if (mode == RsMode::InfluencedByRs) require_range("r_s", r_s, params.r_i, params.r_o);
  const int n = grid_.nx * grid_.ny;
  w_.resize(n);
  d_obs_.resize(n);
  traversable_.resize(n);
  if (mode == RsMode::InfluencedByRs) {
    free_but_r_s_.resize(n);
    d_exact_.resize(n);
  }
  // Half a diagonal step: an edge between two nodes farther than this from every segment
  // cannot cross one (the crossing point would be within half the edge of an endpoint).
  blocked_radius_ = map.is_raster() ? 0.0 : grid_.resolution * std::sqrt(0.5) + 1e-9;
  const bool flat = uniform || mode == RsMode::IgnoringRs;
  std::vector<double> row(static_cast<size_t>(grid_.nx));
  for (int j = 0; j < grid_.ny; ++j) {
    // grid_.point(i, j), coordinate by coordinate: origin + (i, j) * resolution.
    const double y = grid_.origin.y() + j * grid_.resolution;
    map.d_obs_row(grid_.origin.x(), grid_.resolution, y, grid_.nx, row.data());
    for (int i = 0; i < grid_.nx; ++i) {
      const int k = grid_.index(i, j);
      const double d = row[i];
      bool free = map.is_raster() ? !map.raster()->is_occupied(i, j) : d > blocked_radius_;
      if (d < hard_clearance_) free = false;
      if (mode == RsMode::InfluencedByRs) {
        free_but_r_s_[k] = free ? 1 : 0;
        d_exact_[k] = d;
        if (d <= r_s) free = false;
      }
      d_obs_[k] = static_cast<float>(d);
      traversable_[k] = free ? 1 : 0;
      w_[k] = static_cast<float>(flat ? 1.0 : travel_weight(d, params));
    }
  }
}

std::vector<int32_t> WeightGrid::set_r_s(double r_s) {
  if (mode_ != RsMode::InfluencedByRs) throw ParameterError("r_s", "only the influenced mode's grid depends on r_s");
  require_range("r_s", r_s, params_.r_i, params_.r_o);
  std::vector<int32_t> changed;
  const int n = grid_.nx * grid_.ny;
  for (int k = 0; k < n; ++k) {
    // The same double the constructor compared (d_obs_ holds only its float).
    const uint8_t now = (free_but_r_s_[k] && !(d_exact_[k] <= r_s)) ? 1 : 0;
    if (now != traversable_[k]) {
      traversable_[k] = now;
      changed.push_back(k);
    }
  }
  r_s_ = r_s;
  return changed;
}

WeightGrid::WeightGrid(Grid grid, const std::vector<uint8_t>& traversable, std::vector<float> weights)
    : grid_(grid), w_(weights.begin(), weights.end()), traversable_(traversable.begin(), traversable.end()) {
  const size_t n = static_cast<size_t>(grid_.nx) * grid_.ny;
  if (traversable_.size() != n) throw ParameterError("traversable", "size must be nx * ny");
  if (w_.empty()) w_.assign(n, 1.0f);
  if (w_.size() != n) throw ParameterError("weights", "size must be nx * ny");
}

}  // namespace bilateral::core
