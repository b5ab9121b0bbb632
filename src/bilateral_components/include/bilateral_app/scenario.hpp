// Scenario files (config/scenarios/*.yaml): the map, the start, the targets, the r_s levels
// and the regions random trials are drawn from. Shared by every component and the Monte Carlo
// runner, so all of them agree on the experiment.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::app {

// The scenario's own keys (param_decl.hpp); the safety facts are the core's (experiment_decl).
namespace scenario_decl {
inline constexpr core::ParamDecl reach_tolerance =
    core::positive_param("reach_tolerance", 0.15, 1, "m", "metres from a target that count as arrived");
inline constexpr core::ParamDecl trial_timeout_s =
    core::positive_param("trial_timeout_s", 60, 86400, "s", "a trial not ended by then is timed out");
}  // namespace scenario_decl

struct TrialRegion {
  core::Vec2 min, max;
};

/// What a trial should end as (the scenario's `expect`, or derived from the map per trial).
enum class Outcome {
  Reached,      // arrived at its original target without contact
  Redefined,    // the target was unreachable; arrived at the redefined target (thesis III-C)
  Blocked,      // stopped and asking for help when the trial ended
  Collided,     // touched an obstacle: a crash
  TimedOut,     // none of the above when the trial ended
  Interrupted,  // the run was stopped (Ctrl-C, SIGTERM) while this trial was in progress
  NotRun,       // the run ended (crash, Ctrl-C) before this trial started
};
const char* to_string(Outcome o);
/// "reached", "redefined" or "blocked" (what a scenario may expect); invalid_argument otherwise.
Outcome expectable_outcome_from_string(const std::string& s);

struct Scenario {
  std::string name;
  // The room a fleet's UAVs share (the `room` key): UAVs flying scenarios of the same room see
  // each other on /fleet/position; without it each UAV flies a copy of its own (fleet_room()).
  std::string room;
  std::string file;
  core::ObstacleMap map;
  Eigen::Vector3d start{0, 0, 1};
  std::vector<core::Vec2> targets;
  // The safety facts, declared in the core (core::experiment_decl).
  double r_i = core::experiment_decl::r_i.default_value;
  double r_o = core::experiment_decl::r_o.default_value;
  int levels = static_cast<int>(core::experiment_decl::levels.default_value);
  double uav_radius = core::experiment_decl::uav_radius.default_value;
  // Grid nodes closer to an obstacle than this are not traversable in every r_s mode: a gap
  // narrower than 2 hard_clearance is a wall to the planner. Default r_i; never below the UAV
  // radius.
  double hard_clearance = r_i;
  // The least gap r_i must leave between the UAV's body and a wall (r_i >= uav_radius +
  // min_clearance): the position error under the modelled disturbance, 0.05 m measured.
  double min_clearance = core::experiment_decl::min_clearance.default_value;
  // A redefined target (unreachable x_t) is the closest reachable point at least this far from
  // every obstacle, so the UAV can hold it under the disturbance without help. Default r_o.
  double hold_clearance = r_o;
  double reach_tolerance = scenario_decl::reach_tolerance.default_value;
  double trial_timeout_s = scenario_decl::trial_timeout_s.default_value;
  Outcome expect = Outcome::Reached;  // of the scenario's own targets
  bool expect_given = false;
  std::vector<TrialRegion> regions;
  /// The clearance of a random start or target: the hard clearance plus the reach tolerance,
  /// so that every point within the tolerance of it (where the UAV may hold) is traversable.
  double trial_point_clearance() const { return hard_clearance + reach_tolerance; }
};

/// Loads and validates a scenario; ConfigError names the file, key and reason.
Scenario load_scenario(const std::string& path);

/// Start and per-trial targets. trials == 1 without a seed override: the scenario's start and
/// first target. trials > 1: a random start in region 0, then targets alternating between the
/// regions (1, 0, 1, ...), each with clearance of at least trial_point_clearance(); deterministic
/// in the seed.
struct TrialPlan {
  Eigen::Vector3d start{0, 0, 1};
  std::vector<core::Vec2> targets;
};
TrialPlan make_trial_plan(const Scenario& s, int trials, uint64_t seed);

/// A fleet sharing the room, one trial: each UAV a start in one trial region and a target in the
/// other (region 0 to 1 when `upward`, else 1 to 0: the fleet crosses the way one UAV does), every
/// start and every target fleet_spacing() from the others' and trial_point_clearance() from the
/// obstacles; deterministic in the seed. ConfigError when the regions cannot hold them.
std::vector<TrialPlan> fleet_trial_plans(const Scenario& s, int uavs, uint64_t seed, bool upward);
/// The room UAV `uav` (its namespace) is in: the scenario's `room`, or a copy of its own.
inline std::string fleet_room(const Scenario& s, const std::string& uav) {
  return s.room.empty() ? s.name + uav : s.room;
}
/// How far apart the fleet's starts and targets are drawn: two radii and the hard clearance, so
/// a UAV hovering at one leaves the planner a traversable node at the next.
inline double fleet_spacing(const Scenario& s) { return 2 * s.uav_radius + s.hard_clearance; }

}  // namespace bilateral::app
