// The whole control loop in lockstep simulated time, with the same core classes the DDS
// components use (planner, setpoint selector, controller, quadrotor model, parameter handler,
// haptic scheduler, simulated operator), the same parameter files read by the same loaders,
// and the same referee as mission_monitor; no DDS: far faster than real time, deterministic.
#pragma once
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_app/target_analysis.hpp"
#include "bilateral_app/trial_referee.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_core/simulated_operator.hpp"

namespace bilateral::app {

struct LockstepConfig {
  PlannerConfig planner;
  core::SetpointSelectorParams selector;
  core::PositionControllerParams controller;
  core::QuadrotorParams model;
  core::SimulatedOperatorParams op;
  bool operator_absent = false;
  double haptic_period = 3.0;
  double physics_dt = 0.005;
  double control_dt = 0.02;
  double timeout = 60;
  bool run_to_timeout = false;    // every trial lasts its whole timeout (RefereeParams)
  std::ostream* trace = nullptr;  // when set: one line per event and per simulated second
};

/// Reads every component's parameter file from config_dir ("" = the installed config) with the
/// components' own loaders. profile: attentive, slow or absent.
LockstepConfig load_lockstep_config(const Scenario& sc, const std::string& config_dir, const std::string& profile);

/// One thread's runner: its own planner grid and target analyser (they hold search state).
class LockstepRunner {
 public:
  LockstepRunner(const Scenario& sc, LockstepConfig cfg);
  /// One trial from start to target (the planner plans at t = 0 from the start), judged by the
  /// TrialReferee against its expectation.
  TrialVerdict run(const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed);
  /// Trial k of a Monte Carlo series: a random start/target pair on opposite sides
  /// (alternating direction), seeded by (seed, k) only, so any order or sharding of the trials
  /// gives the same verdicts.
  TrialVerdict run_trial(int k, uint64_t seed);
  LockstepConfig& config() { return cfg_; }

 private:
  const Scenario& sc_;
  LockstepConfig cfg_;
  core::WeightGrid grid_;
  TargetAnalyser analyser_;
};

/// A passage: the trial ended in (0.5 m around) the trial region of its target.
bool passed(const Scenario& sc, const TrialVerdict& v);

}  // namespace bilateral::app
