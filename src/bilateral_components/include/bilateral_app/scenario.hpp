// Scenario files (config/scenarios/*.yaml): the map, the start, the targets, the r_s levels
// and the regions random trials are drawn from. Shared by every component and the Monte Carlo
// runner, so all of them agree on the experiment.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bilateral_core/obstacle_map.hpp"

namespace bilateral::app {

struct TrialRegion {
  core::Vec2 min, max;
};

struct Scenario {
  std::string name;
  std::string file;
  core::ObstacleMap map;
  Eigen::Vector3d start{0, 0, 1};
  std::vector<core::Vec2> targets;
  double r_i = 0.31, r_o = 0.62;
  int levels = 12;
  double uav_radius = 0.26;
  double trial_timeout_s = 60;
  std::vector<TrialRegion> regions;
};

/// Loads and validates a scenario; ConfigError names the file, key and reason.
Scenario load_scenario(const std::string& path);

/// Start and per-trial targets. trials == 1 without a seed override: the scenario's start and
/// first target. trials > 1: a random start in region 0, then targets alternating between the
/// regions (1, 0, 1, ...), each with clearance above r_o + 0.1 m; deterministic in the seed.
struct TrialPlan {
  Eigen::Vector3d start{0, 0, 1};
  std::vector<core::Vec2> targets;
};
TrialPlan make_trial_plan(const Scenario& s, int trials, uint64_t seed);

}  // namespace bilateral::app
