// The whole control loop in lockstep simulated time, with the same core classes the DDS
// components use (planner, setpoint selector, controller, quadrotor model, parameter handler,
// haptic scheduler, simulated operator) and no DDS: far faster than real time, deterministic.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>

#include "bilateral_app/scenario.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_core/simulated_operator.hpp"

namespace bilateral::app {

struct LockstepConfig {
  core::TravelWeightParams weights;
  core::AStarOptions astar;
  core::SetpointSelectorParams selector;
  core::PositionControllerParams controller;
  core::QuadrotorParams model;
  core::SimulatedOperatorParams op;
  double haptic_period = 3.0;
  double physics_dt = 0.005;
  double control_dt = 0.02;
  double reach_tolerance = 0.15;
  double timeout = 60;
  std::ostream* trace = nullptr;  // when set: one line per event and per simulated second
};

struct TrialResult {
  bool reached = false;
  bool passed = false;          // crossed from the start's side of the map to the target's
  double time_to_target = 0;
  int collisions = 0;
  int help_requests = 0;
  int interventions = 0;
  double min_clearance = 1e9;   // min d_obs(x_c)
  double max_incursion = 0;     // max (r_s - d_obs(x_c)), the deepest breach of the r_s band
};

/// One trial from start to target (the planner plans at t = 0 from the start).
TrialResult run_lockstep_trial(const Scenario& sc, const core::WeightGrid& grid, const LockstepConfig& cfg,
                               const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed);

}  // namespace bilateral::app
