#include "bilateral_app/params.hpp"

#include <algorithm>
#include <cstdlib>

#include "bilateral_core/errors.hpp"

namespace bilateral::app {
namespace {
// Runs a core validation and turns its ParameterError into a ConfigError for the file.
template <class F>
void validated(const io::YamlDoc& doc, const std::string& prefix, F&& f) {
  try {
    f();
  } catch (const core::ParameterError& e) {
    doc.fail(prefix + e.parameter(), e.what());
  }
}
}  // namespace

PlannerConfig planner_config(const io::YamlDoc& doc, const Scenario& sc) {
  doc.reject_unknown("", {"alpha", "beta", "chi", "rs_mode", "allow_corner_cutting", "flight_height"});
  PlannerConfig c;
  c.weights.r_i = sc.r_i;
  c.weights.r_o = sc.r_o;
  c.weights.alpha = doc.get_double("alpha", c.weights.alpha);
  c.weights.beta = doc.get_double("beta", c.weights.beta);
  c.astar.chi = doc.get_double("chi", c.astar.chi);
  c.astar.allow_corner_cutting = doc.get_bool("allow_corner_cutting", false);
  c.flight_height = doc.get_double("flight_height", 1.0);
  c.hard_clearance = sc.hard_clearance;
  c.astar.redefined_clearance = sc.hold_clearance;
  validated(doc, "", [&] {
    c.mode = core::rs_mode_from_string(doc.get_string("rs_mode", "aware"));
    c.weights.validate();
    c.astar.validate();
  });
  return c;
}

core::WeightGrid make_weight_grid(const Scenario& sc, const PlannerConfig& c, double r_s) {
  const double rs = c.mode == core::RsMode::InfluencedByRs ? std::clamp(r_s, sc.r_i, sc.r_o) : 0.0;
  return core::WeightGrid(sc.map, c.weights, c.mode, rs, false, c.hard_clearance);
}

SelectorConfig selector_config(const io::YamlDoc& doc) {
  doc.reject_unknown("", {"rate_hz", "r_max", "target_tolerance", "blocked_time", "progress_epsilon",
                          "help_repeat_period", "relocation_margin", "state_timeout", "breach_warnings"});
  SelectorConfig c;
  auto& p = c.params;
  p.r_max = doc.get_double("r_max", p.r_max);
  p.target_tolerance = doc.get_double("target_tolerance", p.target_tolerance);
  p.blocked_time = doc.get_double("blocked_time", p.blocked_time);
  p.progress_epsilon = doc.get_double("progress_epsilon", p.progress_epsilon);
  p.help_repeat_period = doc.get_double("help_repeat_period", p.help_repeat_period);
  p.relocation_margin = doc.get_double("relocation_margin", p.relocation_margin);
  c.rate_hz = doc.get_double("rate_hz", c.rate_hz);
  c.state_timeout = doc.get_double("state_timeout", c.state_timeout);
  c.breach_warnings = doc.get_bool("breach_warnings", true);
  if (!(c.rate_hz > 0 && c.rate_hz <= 1000)) doc.fail("rate_hz", "must be in (0, 1000]");
  if (!(c.state_timeout > 0)) doc.fail("state_timeout", "must be positive");
  validated(doc, "", [&] { p.validate(); });
  return c;
}

ControllerConfig controller_config(const io::YamlDoc& doc) {
  doc.reject_unknown("", {"kp", "kd", "euler_angle_max", "altitude", "kz", "vz_max", "yaw_ref", "k_yaw", "yaw_rate_max",
                          "timeout", "watchdog_hz", "rate_hz", "trigger"});
  ControllerConfig c;
  auto& p = c.params;
  p.kp = doc.get_double("kp", p.kp);
  p.kd = doc.get_double("kd", p.kd);
  p.euler_angle_max = doc.get_double("euler_angle_max", p.euler_angle_max);
  p.altitude = doc.get_double("altitude", p.altitude);
  p.kz = doc.get_double("kz", p.kz);
  p.vz_max = doc.get_double("vz_max", p.vz_max);
  p.yaw_ref = doc.get_double("yaw_ref", p.yaw_ref);
  p.k_yaw = doc.get_double("k_yaw", p.k_yaw);
  p.yaw_rate_max = doc.get_double("yaw_rate_max", p.yaw_rate_max);
  c.timeout = doc.get_double("timeout", c.timeout);
  c.watchdog_hz = doc.get_double("watchdog_hz", c.watchdog_hz);
  c.rate_hz = doc.get_double("rate_hz", c.rate_hz);
  if (!(c.rate_hz > 0 && c.rate_hz <= 1000)) doc.fail("rate_hz", "must be in (0, 1000]");
  const std::string trigger = doc.get_string("trigger", "setpoint");
  if (trigger != "state" && trigger != "setpoint") doc.fail("trigger", "must be 'state' or 'setpoint'");
  c.on_setpoint = trigger == "setpoint";
  if (!(c.timeout > 0)) doc.fail("timeout", "must be positive");
  if (!(c.watchdog_hz > 0 && c.watchdog_hz <= 1000)) doc.fail("watchdog_hz", "must be in (0, 1000]");
  validated(doc, "", [&] { p.validate(); });
  return c;
}

SimConfig sim_config(const io::YamlDoc& doc, const Scenario& sc) {
  doc.reject_unknown("", {"state_rate_hz", "physics_rate_hz", "cmd_timeout", "model"});
  doc.reject_unknown(
      "model", {"euler_angle_max", "tau_tilt", "drag", "vz_max", "tau_vz", "yaw_rate_max", "tau_yaw", "hover_gain",
                "disturbance_sigma", "disturbance_tau", "disturbance_intensity", "wall_gain", "wall_length"});
  SimConfig c;
  auto& q = c.model;
  q.uav_radius = sc.uav_radius;
  q.euler_angle_max = doc.get_double("model.euler_angle_max", q.euler_angle_max);
  q.tau_tilt = doc.get_double("model.tau_tilt", q.tau_tilt);
  q.drag = doc.get_double("model.drag", q.drag);
  q.vz_max = doc.get_double("model.vz_max", q.vz_max);
  q.tau_vz = doc.get_double("model.tau_vz", q.tau_vz);
  q.yaw_rate_max = doc.get_double("model.yaw_rate_max", q.yaw_rate_max);
  q.tau_yaw = doc.get_double("model.tau_yaw", q.tau_yaw);
  q.hover_gain = doc.get_double("model.hover_gain", q.hover_gain);
  q.disturbance_sigma = doc.get_double("model.disturbance_sigma", q.disturbance_sigma);
  q.disturbance_tau = doc.get_double("model.disturbance_tau", q.disturbance_tau);
  q.disturbance_intensity = doc.get_double("model.disturbance_intensity", q.disturbance_intensity);
  q.wall_gain = doc.get_double("model.wall_gain", q.wall_gain);
  q.wall_length = doc.get_double("model.wall_length", q.wall_length);
  c.state_rate_hz = doc.get_double("state_rate_hz", c.state_rate_hz);
  c.physics_rate_hz = doc.get_double("physics_rate_hz", c.physics_rate_hz);
  c.cmd_timeout = doc.get_double("cmd_timeout", c.cmd_timeout);
  if (!(c.state_rate_hz > 0 && c.state_rate_hz <= 1000)) doc.fail("state_rate_hz", "must be in (0, 1000]");
  if (!(c.physics_rate_hz >= c.state_rate_hz && c.physics_rate_hz <= 10000)) {
    doc.fail("physics_rate_hz", "must be in [state_rate_hz, 10000]");
  }
  if (!(c.cmd_timeout > 0)) doc.fail("cmd_timeout", "must be positive");
  validated(doc, "model.", [&] { q.validate(); });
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

OperatorConfig operator_config(const io::YamlDoc& doc, const Scenario& sc, const std::string& profile) {
  doc.reject_unknown("", {"reaction_time", "step_interval", "start_delay", "next_target_delay", "target_input",
                          "min_level", "raise_distance", "moved_on", "myo_rate_hz", "hand_rate_hz"});
  doc.reject_unknown("reaction_time", {"attentive", "slow"});
  if (profile != "attentive" && profile != "slow" && profile != "absent") {
    throw io::ConfigError(doc.file(), "reaction_time",
                          "operator profile '" + profile + "' is not attentive, slow or absent");
  }
  OperatorConfig c;
  auto& p = c.params;
  p.reaction_time =
      profile == "absent" ? -1.0 : doc.get_double("reaction_time." + profile, profile == "slow" ? 4.0 : 1.0);
  p.step_interval = doc.get_double("step_interval", p.step_interval);
  p.min_level = doc.get_int("min_level", p.min_level);
  p.raise_distance = doc.get_double("raise_distance", p.raise_distance);
  p.moved_on = doc.get_double("moved_on", p.moved_on);
  p.top_level = sc.levels - 1;
  p.clear_distance = sc.r_o + 0.05;
  c.start_delay = doc.get_double("start_delay", c.start_delay);
  c.next_target_delay = doc.get_double("next_target_delay", c.next_target_delay);
  c.target_input = doc.get_string("target_input", c.target_input);
  c.myo_rate_hz = doc.get_double("myo_rate_hz", c.myo_rate_hz);
  c.hand_rate_hz = doc.get_double("hand_rate_hz", c.hand_rate_hz);
  if (c.target_input != "gesture" && c.target_input != "click") doc.fail("target_input", "must be gesture or click");
  if (!(c.myo_rate_hz > 0 && c.myo_rate_hz <= 100)) doc.fail("myo_rate_hz", "must be in (0, 100]");
  if (!(c.hand_rate_hz > 0 && c.hand_rate_hz <= 1000)) doc.fail("hand_rate_hz", "must be in (0, 1000]");
  if (!(c.start_delay >= 0)) doc.fail("start_delay", "must not be negative");
  validated(doc, "", [&] { p.validate(); });
  return c;
}

ParameterHandlerConfig parameter_handler_config(const io::YamlDoc& doc, const Scenario& sc) {
  doc.reject_unknown("", {"initial_level", "roll_steps_per_level", "invert_roll"});
  ParameterHandlerConfig c;
  auto& p = c.params;
  p.r_i = sc.r_i;
  p.r_o = sc.r_o;
  p.levels = sc.levels;
  p.initial_level = doc.get_int("initial_level", -1);
  p.roll_steps_per_level = doc.get_int("roll_steps_per_level", 1);
  p.invert_roll = doc.get_bool("invert_roll", false);
  validated(doc, "", [&] { core::ParameterHandler check(p); });
  return c;
}

FeedbackConfig feedback_config(const io::YamlDoc& doc) {
  doc.reject_unknown("", {"period", "intensity", "tick_hz", "cue_codes"});
  FeedbackConfig c;
  c.params.period = doc.get_double("period", 3.0);
  const int intensity = doc.get_int("intensity", 255);
  if (intensity < 1 || intensity > 255) doc.fail("intensity", "must be in 1..255");
  c.params.intensity = static_cast<uint8_t>(intensity);
  c.tick_hz = doc.get_double("tick_hz", 20);
  if (!(c.tick_hz > 0 && c.tick_hz <= 1000)) doc.fail("tick_hz", "must be in (0, 1000]");
  // Warning_Constants HELP_REQUESTED_BLOCKED 1, STATE_LOST 4, DEVICE_LOST 5, COLLISION 7.
  c.cue_codes = {1, 4, 5, 7};
  if (doc.has("cue_codes")) {
    c.cue_codes.clear();
    for (const auto& code : doc.at("cue_codes")) {
      const int v = code.as<int>();
      if (v < 1 || v > 255) doc.fail("cue_codes", "warning codes are 1..255");
      c.cue_codes.push_back(v);
    }
  }
  validated(doc, "", [&] { core::HapticScheduler check(c.params); });
  return c;
}

TaskManagerConfig task_manager_config(const io::YamlDoc& doc) {
  doc.reject_unknown("", {"hand_timeout", "hand_to_map"});
  doc.reject_unknown("hand_to_map", {"offset", "scale", "yaw"});
  TaskManagerConfig c;
  c.params.hand_timeout = doc.get_double("hand_timeout", 0.5);
  if (doc.has("hand_to_map.offset")) c.hand_offset = doc.require_vec2("hand_to_map.offset");
  c.hand_scale = doc.get_double("hand_to_map.scale", 1.0);
  c.hand_yaw = doc.get_double("hand_to_map.yaw", 0.0);
  if (!(c.hand_scale > 0)) doc.fail("hand_to_map.scale", "must be positive");
  validated(doc, "", [&] { core::TaskManager check(c.params); });
  return c;
}

}  // namespace bilateral::app
