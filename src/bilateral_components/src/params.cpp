#include "bilateral_app/params.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bilateral_core/errors.hpp"
#include "bilateral_io/config_error.hpp"

namespace bilateral::app {
namespace {
// Runs a core validation and turns its ParameterError into a ConfigError for the file (or
// --param) the value came from.
template <class F>
void validated(const Params& v, const std::string& prefix, F&& f) {
  try {
    f();
  } catch (const core::ParameterError& e) {
    v.fail(prefix + e.parameter(), e.reason());
  }
}
}  // namespace

PlannerConfig planner_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides) {
  const Params v = Params::load(param_table("path_generator"), doc, overrides);
  PlannerConfig c;
  c.weights.r_i = sc.r_i;
  c.weights.r_o = sc.r_o;
  c.weights.alpha = v.real("alpha");
  c.weights.beta = v.real("beta");
  c.astar.chi = v.real("chi");
  c.astar.allow_corner_cutting = v.boolean("allow_corner_cutting");
  c.flight_height = v.real("flight_height");
  c.hard_clearance = sc.hard_clearance;
  c.astar.redefined_clearance = sc.hold_clearance;
  c.fleet_rate_hz = v.real("fleet_rate_hz");
  c.keep_apart = v.boolean("keep_apart");
  c.fleet_timeout = v.real("fleet_timeout");
  c.fleet_replan_distance = v.real("fleet_replan_distance");
  c.fleet_replan_hz = v.real("fleet_replan_hz");
  c.fleet_lookahead = v.real("fleet_lookahead");
  c.fleet_retreat = v.real("fleet_retreat");
  c.fleet_margin = v.real("fleet_margin");
  validated(v, "", [&] {
    c.mode = core::rs_mode_from_string(v.text("rs_mode"));
    c.weights.validate();
    c.astar.validate();
  });
  return c;
}

bool fleet_priority(const std::string& a, const std::string& b) {
  // Shorter first, then in order: the numbers of equal prefixes compare as numbers.
  return a.size() != b.size() ? a.size() < b.size() : a < b;
}

core::WeightGrid make_weight_grid(const Scenario& sc, const PlannerConfig& c, double r_s,
                                  const core::ObstacleMap* map) {
  const double rs = c.mode == core::RsMode::InfluencedByRs ? std::clamp(r_s, sc.r_i, sc.r_o) : 0.0;
  return core::WeightGrid(map ? *map : sc.map, c.weights, c.mode, rs, false, c.hard_clearance);
}

SelectorConfig selector_config(const io::YamlDoc& doc, const Overrides& overrides) {
  const Params v = Params::load(param_table("setpoint_selector"), doc, overrides);
  SelectorConfig c;
  auto& p = c.params;
  p.r_max = v.real("r_max");
  p.target_tolerance = v.real("target_tolerance");
  p.blocked_time = v.real("blocked_time");
  p.progress_epsilon = v.real("progress_epsilon");
  p.help_repeat_period = v.real("help_repeat_period");
  p.help_clear_distance = v.real("help_clear_distance");
  p.relocation_margin = v.real("relocation_margin");
  c.rate_hz = v.real("rate_hz");
  c.state_timeout = v.real("state_timeout");
  c.breach_warnings = v.boolean("breach_warnings");
  c.keep_apart = v.boolean("keep_apart");
  c.fleet_timeout = v.real("fleet_timeout");
  validated(v, "", [&] { p.validate(); });
  return c;
}

ControllerConfig controller_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides) {
  const Params v = Params::load(param_table("position_controller"), doc, overrides);
  ControllerConfig c;
  auto& p = c.params;
  p.kp = v.real("kp");
  p.kd = v.real("kd");
  p.euler_angle_max = v.real("euler_angle_max");
  p.altitude = v.real("altitude");
  p.kz = v.real("kz");
  p.vz_max = v.real("vz_max");
  p.yaw_ref = v.real("yaw_ref");
  p.k_yaw = v.real("k_yaw");
  p.yaw_rate_max = v.real("yaw_rate_max");
  p.gust_accel = v.real("gust_accel");
  p.kp_max = v.real("kp_max");
  p.approach_limit = v.boolean("approach_limit");
  p.stop_latency = v.real("stop_latency");
  c.uav_radius = sc.uav_radius;
  c.r_i = std::min(sc.r_i, sc.hard_clearance);  // paths may pass that close: brake short of it, not of r_i
  c.timeout = v.real("timeout");
  c.watchdog_hz = v.real("watchdog_hz");
  c.rate_hz = v.real("rate_hz");
  c.on_setpoint = v.text("trigger") == "setpoint";
  c.start_readers = v.integer("start_readers");
  validated(v, "", [&] { p.validate(); });
  return c;
}

SimConfig sim_config(const io::YamlDoc& doc, const Scenario& sc, const Overrides& overrides) {
  const Params v = Params::load(param_table("uav_sim"), doc, overrides);
  SimConfig c;
  auto& q = c.model;
  q.uav_radius = sc.uav_radius;
  q.euler_angle_max = v.real("model.euler_angle_max");
  q.tau_tilt = v.real("model.tau_tilt");
  q.drag = v.real("model.drag");
  q.vz_max = v.real("model.vz_max");
  q.tau_vz = v.real("model.tau_vz");
  q.yaw_rate_max = v.real("model.yaw_rate_max");
  q.tau_yaw = v.real("model.tau_yaw");
  q.hover_gain = v.real("model.hover_gain");
  q.disturbance_sigma = v.real("model.disturbance_sigma");
  q.disturbance_tau = v.real("model.disturbance_tau");
  q.disturbance_intensity = v.real("model.disturbance_intensity");
  q.wall_gain = v.real("model.wall_gain");
  q.wall_length = v.real("model.wall_length");
  c.state_rate_hz = v.real("state_rate_hz");
  c.physics_rate_hz = v.real("physics_rate_hz");
  c.cmd_timeout = v.real("cmd_timeout");
  c.start_readers = v.integer("start_readers");
  if (c.physics_rate_hz < c.state_rate_hz) v.fail("physics_rate_hz", "must be at least state_rate_hz");
  validated(v, "model.", [&] { q.validate(); });
  if (1.0 / c.physics_rate_hz > q.max_step()) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "%.6g Hz integrates in steps over half the model's shortest time constant (%.3g s): at least %.4g Hz",
                  c.physics_rate_hz, 2 * q.max_step(), 1.0 / q.max_step());
    v.fail("physics_rate_hz", why);
  }
  return c;
}

double parse_disturbance(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v >= 0 && v <= 100)) {
    throw io::ConfigError("--disturbance", "", "'" + text + "' is not a disturbance intensity in [0, 100]");
  }
  return v;
}

OperatorConfig operator_config(const io::YamlDoc& doc, const Scenario& sc, const std::string& profile,
                               const Overrides& overrides) {
  const Params v = Params::load(param_table("operator_sim"), doc, overrides);
  if (profile != "attentive" && profile != "slow" && profile != "absent") {
    throw io::ConfigError(doc.file(), "reaction_time",
                          "operator profile '" + profile + "' is not attentive, slow or absent");
  }
  OperatorConfig c;
  auto& p = c.params;
  p.reaction_time = profile == "absent" ? -1.0 : v.real("reaction_time." + profile);
  p.step_interval = v.real("step_interval");
  p.min_level = v.integer("min_level");
  p.raise_distance = v.real("raise_distance");
  p.moved_on = v.real("moved_on");
  p.top_level = sc.levels - 1;
  p.clear_distance = sc.r_o + 0.05;
  c.start_delay = v.real("start_delay");
  c.confirm_timeout = v.real("confirm_timeout");
  c.next_target_delay = v.real("next_target_delay");
  c.target_input = v.text("target_input");
  c.myo_rate_hz = v.real("myo_rate_hz");
  c.hand_rate_hz = v.real("hand_rate_hz");
  validated(v, "", [&] { p.validate(); });
  return c;
}

ParameterHandlerConfig parameter_handler_config(const io::YamlDoc& doc, const Scenario& sc,
                                                const Overrides& overrides) {
  const Params v = Params::load(param_table("parameter_handler"), doc, overrides);
  ParameterHandlerConfig c;
  auto& p = c.params;
  p.r_i = sc.r_i;
  p.r_o = sc.r_o;
  p.levels = sc.levels;
  p.initial_level = v.integer("initial_level");
  p.roll_steps_per_level = v.integer("roll_steps_per_level");
  p.invert_roll = v.boolean("invert_roll");
  validated(v, "", [&] { core::ParameterHandler check(p); });
  return c;
}

FeedbackConfig feedback_config(const io::YamlDoc& doc, const Overrides& overrides) {
  const Params v = Params::load(param_table("feedback_generator"), doc, overrides);
  FeedbackConfig c;
  c.params.period = v.real("period");
  c.params.intensity = static_cast<uint8_t>(v.integer("intensity"));
  c.tick_hz = v.real("tick_hz");
  c.cue_codes = v.int_list("cue_codes");
  validated(v, "", [&] { core::HapticScheduler check(c.params); });
  return c;
}

TaskManagerConfig task_manager_config(const io::YamlDoc& doc, const Overrides& overrides) {
  const Params v = Params::load(param_table("task_manager"), doc, overrides);
  TaskManagerConfig c;
  c.params.hand_timeout = v.real("hand_timeout");
  c.hand_offset = v.vec2("hand_to_map.offset");
  c.hand_scale = v.real("hand_to_map.scale");
  c.hand_yaw = v.real("hand_to_map.yaw");
  validated(v, "", [&] { core::TaskManager check(c.params); });
  return c;
}

}  // namespace bilateral::app
