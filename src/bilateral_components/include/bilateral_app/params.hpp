// Reading each component's parameter file (config/components/*.yaml) and its --param
// overrides into the core's parameter structs, through the component's parameter table
// (param_table.hpp: defaults, ranges, units, descriptions), in one place. The structs below
// carry no defaults of their own: only these loaders fill them, from the tables. the DDS components and
// the Monte Carlo runner use the same files and therefore the same numbers. Unknown keys and
// out-of-range values are ConfigErrors naming the file (or --param) and the key.
#pragma once
#include <string>

#include "bilateral_app/param_table.hpp"
#include "bilateral_app/scenario.hpp"
#include <vector>

#include "bilateral_core/astar.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_core/simulated_operator.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bilateral::app {

/// --param component.key=value overrides (each component takes the ones naming it).
using Overrides = std::vector<std::string>;

struct PlannerConfig {
  core::TravelWeightParams weights;  // r_i, r_o from the scenario
  core::AStarOptions astar;          // redefined_clearance = the scenario's hold_clearance
  core::RsMode mode{};
  double flight_height{};
  double hard_clearance{};  // the scenario's
  // A fleet (/fleet/position): where this UAV is, for the others, and the others kept apart from.
  double fleet_rate_hz{};          // this UAV's position published at most this often
  bool keep_apart{};               // the other UAVs are obstacles of this planner
  double fleet_timeout{};          // an other UAV not heard of for this long is gone
  double fleet_replan_distance{};  // an other UAV moved this far since the last plan: plan again
  double fleet_replan_hz{};        // ... at most this often
  double fleet_lookahead{};        // s: a UAV with the right of way is kept apart from along its next this long
  double fleet_retreat{};          // m: how far a lower UAV backs off out of a higher one's way
  double fleet_margin{};           // m: the others' discs are planned around this much wider
};
/// The fleet's right of way: true when UAV a goes before UAV b (their names, the namespaces: the
/// lower number first, "/uav2" before "/uav10"). Every UAV's planner agrees on it.
bool fleet_priority(const std::string& a, const std::string& b);
PlannerConfig planner_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides = {});
/// The planning grid of the path generator (and of everything that must plan as it does):
/// eq. (2) weights, the hard clearance, and r_s where the mode uses it.
/// map: another map to plan on (the scenario's with the fleet's other UAVs), else the scenario's.
core::WeightGrid make_weight_grid(const Scenario& sc, const PlannerConfig& c, double r_s,
                                  const core::ObstacleMap* map = nullptr);

struct SelectorConfig {
  core::SetpointSelectorParams params;
  double rate_hz{};
  double state_timeout{};
  bool breach_warnings{};
  bool keep_apart{};       // the fleet's other UAVs are obstacles of the line of sight and relocation
  double fleet_timeout{};  // an other UAV not heard of for this long is gone
};
SelectorConfig selector_config(const io::YamlDoc& doc, const Overrides& overrides = {});

struct ControllerConfig {
  core::PositionControllerParams params;
  double timeout{};
  double watchdog_hz{};
  double rate_hz{};     // cmd_vel rate: computed on state samples, at most this often
  bool on_setpoint{};   // trigger "setpoint" (default) or "state" (compute on state samples)
  double uav_radius{};  // the scenario's: the contact margin of the clearance-aware gains
  double r_i{};  // the scenario's r_i (or its hard_clearance, if smaller): the overshoot prevention stops before it
  int start_readers{};  // the shell waits for this many /uav/cmd_vel readers before the first command
};
ControllerConfig controller_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides = {});

struct SimConfig {
  core::QuadrotorParams model;  // uav_radius from the scenario
  double state_rate_hz{};
  double physics_rate_hz{};
  double cmd_timeout{};
  int start_readers{};  // the shell waits for this many /uav/state readers before the first tick
};
SimConfig sim_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides = {});
/// The --disturbance option of uav_sim, the flight-lab emulator, the launch scripts and
/// monte_carlo: a number in [0, 100]; ConfigError("--disturbance") otherwise.
double parse_disturbance(const std::string& text);

struct OperatorConfig {
  core::SimulatedOperatorParams params;  // reaction_time for the chosen profile
  double start_delay{};
  double next_target_delay{};
  double confirm_timeout{};
  std::string target_input{};
  double myo_rate_hz{};
  double hand_rate_hz{};
};
/// profile: attentive, slow or absent (absent: reaction_time < 0).
OperatorConfig operator_config(const io::YamlDoc& doc, const Scenario& sc, const std::string& profile,
                               const Overrides& overrides = {});

struct ParameterHandlerConfig {
  core::ParameterHandlerParams params;  // r_i, r_o, levels from the scenario
};
ParameterHandlerConfig parameter_handler_config(const io::YamlDoc& doc, const Scenario& sc,
                                                const Overrides& overrides = {});

struct FeedbackConfig {
  core::HapticSchedulerParams params;
  double tick_hz{};
  /// The warning codes the operator feels (default: help requests, state and device loss,
  /// collisions); breaches and target-reached are on the screen only.
  std::vector<int> cue_codes;
};
FeedbackConfig feedback_config(const io::YamlDoc& doc, const Overrides& overrides = {});

struct TaskManagerConfig {
  core::TaskManagerParams params;
  core::Vec2 hand_offset{0, 0};  // hand_to_map: map = offset + scale * R(yaw) * hand
  double hand_scale{};
  double hand_yaw{};
};
TaskManagerConfig task_manager_config(const io::YamlDoc& doc, const Overrides& overrides = {});

}  // namespace bilateral::app
