// The whole system in lockstep simulated time: the same node classes the component executables
// wrap (uav_sim, path_generator, setpoint_selector, position_controller, parameter_handler,
// feedback_generator, task_manager, operator_sim, mission_monitor), built from the same
// parameter files by the same loaders, wired by topic name on an in-memory bus that delivers
// each message one DDS hop later and runs every node's periodic tick at its own rate (the
// operator's Myo at 10 Hz, as the streamer is polled). No DDS, no wall clock: far faster than
// real time and deterministic. The verdict is mission_monitor's (the TrialReferee).
#pragma once
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_app/target_analysis.hpp"
#include "bilateral_app/trial_referee.hpp"

namespace bilateral::app {

struct LockstepConfig {
  PlannerConfig planner;
  SelectorConfig selector;
  ControllerConfig controller;
  SimConfig sim;
  OperatorConfig op;
  ParameterHandlerConfig parameter_handler;
  FeedbackConfig feedback;
  TaskManagerConfig task_manager;
  bool operator_absent = false;
  // One DDS hop, publisher to subscriber: the loopback median of bench_latency's echo round
  // trip halved (docs/performance.md).
  double hop_latency = 0.0002;
  double timeout = 60;
  bool run_to_timeout = false;    // every trial lasts its whole timeout (RefereeParams)
  std::ostream* trace = nullptr;  // when set: one line per warning, r_s change and target
};

/// Reads every component's parameter file from config_dir ("" = the installed config) with the
/// components' own loaders. profile: attentive, slow or absent.
/// overrides: --param component.key=value, as the components take them.
LockstepConfig load_lockstep_config(const Scenario& sc, const std::string& config_dir, const std::string& profile,
                                    const Overrides& overrides = {});

/// One thread's runner (the nodes of a trial are built per trial; nothing is shared).
class LockstepRunner {
 public:
  LockstepRunner(const Scenario& sc, LockstepConfig cfg);
  /// One trial: the UAV at start, the operator sets the target after its start delay (by hand
  /// and fingers-spread, or a click, as configured); judged by mission_monitor's node against
  /// the expectation derived from the map. seed: the model's disturbances.
  /// scenario_targets: judged against the scenario's own `expect` (a one-trial run of the
  /// scenario's target, as mission_monitor does) instead of the map-derived expectation.
  TrialVerdict run(const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed,
                   bool scenario_targets = false);
  /// Trial k of a Monte Carlo series: a random start/target pair on opposite sides
  /// (alternating direction), seeded by (seed, k) only, so any order or sharding of the trials
  /// gives the same verdicts.
  TrialVerdict run_trial(int k, uint64_t seed);
  /// The plan a live run flies (run_scenario.sh --trials N --seed S: the same make_trial_plan),
  /// as the live run flies it: one set of nodes for the whole series, the operator setting each
  /// target when the one before has ended, so every node's state (the UAV's position, the r_s
  /// level, the operator's memory of its help requests, the model's random stream, seeded
  /// seed * 7919 + 17 as uav_sim is) carries over; a crash, or a trial that ends without arriving
  /// (blocked, timed out: the operator sets the next target only after an arrival), ends the series (the remaining
  /// trials are NotRun), as it ends a live run.
  std::vector<TrialVerdict> run_plan(int trials, uint64_t seed);
  /// A fleet sharing the room: one set of nodes per plan on one bus, UAV u's bound under the
  /// namespace "/uav<u+1>" (as fleet_experiment.sh runs them; /fleet/position shared), each with
  /// its own simulated operator and judged by its own mission_monitor, which also measures its
  /// separation from the others. Ends when every monitor is done; one verdict per UAV.
  std::vector<TrialVerdict> run_fleet(const std::vector<TrialPlan>& plans, uint64_t seed);
  /// Trial k of a fleet sweep: fleet_trial_plans seeded by (seed, k), upward on even k; any
  /// order or sharding of the trials gives the same verdicts.
  std::vector<TrialVerdict> run_fleet_trial(int k, uint64_t seed, int uavs);
  LockstepConfig& config() { return cfg_; }

 private:
  /// Every target of plan flown by one set of nodes, judged trial by trial by mission_monitor.
  std::vector<TrialVerdict> run_series(const TrialPlan& plan, uint64_t seed, bool scenario_targets);
  const Scenario& sc_;
  LockstepConfig cfg_;
};

/// A passage: the trial ended in (0.5 m around) the trial region of its target.
bool passed(const Scenario& sc, const TrialVerdict& v);

}  // namespace bilateral::app
