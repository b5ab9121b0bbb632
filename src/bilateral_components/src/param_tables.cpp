// Every component's parameters, once: key, kind, default, range, unit, description. The
// parameter files in config/components set values; the defaults, ranges and documentation live
// here only (docs/components.md's tables are generated from these by bilateral_params).
#include <cmath>
#include <stdexcept>

#include "bilateral_app/param_table.hpp"

namespace bilateral::app {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using K = ParamKind;

ParamSpec real(const char* key, const char* def, double lo, double hi, const char* unit, const char* what,
               bool lo_open = false) {
  ParamSpec s{key, K::Real, def, lo, hi, lo_open, unit, what, {}};
  return s;
}
ParamSpec positive(const char* key, const char* def, double hi, const char* unit, const char* what) {
  return real(key, def, 0.0, hi, unit, what, true);
}
ParamSpec integer(const char* key, const char* def, double lo, double hi, const char* what) {
  return ParamSpec{key, K::Integer, def, lo, hi, false, "", what, {}};
}
ParamSpec boolean(const char* key, const char* def, const char* what) {
  return ParamSpec{key, K::Boolean, def, -kInf, kInf, false, "", what, {}};
}
ParamSpec text(const char* key, const char* def, std::vector<std::string> choices, const char* what) {
  return ParamSpec{key, K::Text, def, -kInf, kInf, false, "", what, std::move(choices)};
}

ParamSpec dynamic(ParamSpec s) {
  s.dynamic = true;
  return s;
}

std::vector<ParamTable> make_tables() {
  std::vector<ParamTable> t;
  t.push_back(
      {"path_generator",
       {real("alpha", "49", 0, 99, "", "eq. (2) scale factor: centres paths between obstacles"),
        real("beta", "50", 1, 99, "", "eq. (2) offset, at most 99 - alpha: prefers detours away from obstacles"),
        real("chi", "0.99", 0, 1, "", "admissibility factor of the heuristic h", true),
        text("rs_mode", "aware", {"aware", "influenced", "ignoring"},
             "Fig. 7: planning aware of r_i, r_o; influenced by r_s (re-plans on r_s); ignoring r_s"),
        boolean("allow_corner_cutting", "false", "diagonal steps past a blocked node"),
        positive("flight_height", "1.0", 10, "m", "z of the published path")}});
  t.push_back({"setpoint_selector",
               {positive("rate_hz", "50", 1000, "Hz", "setpoint rate (computed on the state sample that makes it due)"),
                dynamic(positive("r_max", "0.6", 10, "m", "R_max: largest distance x_c -> x_sp")),
                positive("target_tolerance", "0.10", 5, "m", "the target counts as reached within this"),
                positive("blocked_time", "2.0", 600, "s", "without progress before asking for help"),
                positive("progress_epsilon", "0.05", 5, "m", "progress that resets the no-progress timer"),
                positive("help_repeat_period", "3.0", 600, "s", "between repeated help requests while blocked"),
                positive("help_clear_distance", "0.3", 5, "m",
                         "a help request is withdrawn once the UAV is this far through the constriction it waited at"),
                real("relocation_margin", "0.005", 0, 1, "m", "x_c is relocated this far outside the r_s border"),
                positive("state_timeout", "0.2", 10, "s", "without /uav/state before hovering with STATE_LOST"),
                boolean("breach_warnings", "true", "publish SAFETY_DISTANCE_BREACHED when d_obs(x_c) < r_s")}});
  t.push_back(
      {"position_controller",
       {dynamic(positive("kp", "2.0", 100, "1/s^2", "desired acceleration per metre of error")),
        dynamic(real("kd", "2.2", 0, 100, "1/s", "damping per m/s")),
        positive("euler_angle_max", "0.21", 0.52, "rad", "must match the drone's configured maximum tilt"),
        positive("altitude", "1.0", 10, "m", "elevation setpoint"),
        dynamic(real("kz", "1.0", 0, 100, "1/s", "altitude gain")),
        positive("vz_max", "0.7", 2, "m/s", "climb rate at linear.z = 1"),
        real("yaw_ref", "0.0", -M_PI, M_PI, "rad", "heading setpoint"),
        real("k_yaw", "1.5", 0, 100, "1/s", "heading gain"),
        positive("yaw_rate_max", "1.75", 6.11, "rad/s", "yaw rate at angular.z = 1"),
        real("gust_accel", "1.0", 0, 20, "m/s^2",
             "clearance-aware gains: a sustained gust this strong pushes the UAV at most half its contact "
             "margin off the setpoint (0: fixed gains)"),
        positive("kp_max", "8.0", 1000, "1/s^2", "the stiffest kp the clearance-aware gains use (never below kp)"),
        text("trigger", "setpoint", {"setpoint", "state"},
             "setpoint: cmd_vel on each setpoint (the thesis's order); state: on a state sample"),
        positive("rate_hz", "50", 1000, "Hz", "trigger state: at most this often"),
        positive("timeout", "0.2", 10, "s", "without setpoint or state before commanding hover"),
        positive("watchdog_hz", "50", 1000, "Hz", "rate of the hover watchdog")}});
  t.push_back({"uav_sim",
               {positive("state_rate_hz", "100", 1000, "Hz", "/uav/state rate"),
                positive("physics_rate_hz", "200", 10000, "Hz",
                         "model integration rate, at least state_rate_hz and 2 / (shortest model time constant): 13.3 "
                         "Hz by default"),
                positive("cmd_timeout", "0.3", 10, "s", "without /uav/cmd_vel before the drone hovers by itself"),
                positive("model.euler_angle_max", "0.21", 0.52, "rad", "tilt at |linear.x| = 1"),
                positive("model.tau_tilt", "0.15", 10, "s", "attitude lag"),
                real("model.drag", "0.35", 0, 10, "1/s", "linear drag"),
                positive("model.vz_max", "0.7", 2, "m/s", "climb rate at linear.z = 1"),
                positive("model.tau_vz", "0.3", 10, "s", "climb lag"),
                positive("model.yaw_rate_max", "1.75", 6.11, "rad/s", "yaw rate at angular.z = 1"),
                positive("model.tau_yaw", "0.2", 10, "s", "yaw lag"),
                real("model.hover_gain", "1.5", 0, 100, "1/s", "the drone's own velocity hold in hover mode"),
                real("model.disturbance_sigma", "0.04", 0, 10, "m/s^2", "disturbance standard deviation in open space"),
                positive("model.disturbance_tau", "0.4", 100, "s", "its correlation time"),
                real("model.disturbance_intensity", "1.0", 0, 100, "", "its scale (the Monte Carlo sweep varies this)"),
                real("model.wall_gain", "2.0", 0, 100, "", "near a wall sigma grows to (1 + wall_gain) x ..."),
                positive("model.wall_length", "0.4", 10, "m", "... decaying with exp(-d_obs / wall_length)")}});
  t.push_back({"operator_sim",
               {real("reaction_time.attentive", "1.0", 0, 600, "s", "from a help cue to the first gesture (attentive)"),
                real("reaction_time.slow", "4.0", 0, 600, "s", "the same for the slow profile (absent never reacts)"),
                positive("step_interval", "0.2", 60, "s", "between one-level roll steps while lowering r_s"),
                real("start_delay", "1.5", 0, 600, "s", "before the first target (discovery)"),
                real("next_target_delay", "1.0", 0, 600, "s", "after TARGET_REACHED before the next target"),
                text("target_input", "gesture", {"gesture", "click"},
                     "hand + fingers-spread, or a click on /operator/select_target"),
                integer("min_level", "0", 0, 255, "never lower r_s below this level"),
                real("moved_on", "0.5", 0, 100, "m", "stop lowering once x_p has moved on this far"),
                real("raise_distance", "1.0", 0, 100, "m", "raise r_s once this far from where help was asked"),
                positive("myo_rate_hz", "10", 100, "Hz", "the Myo's sample rate (the streamer's poll)"),
                positive("hand_rate_hz", "100", 1000, "Hz", "the suit's hand rate, also the decision cycle")}});
  t.push_back({"parameter_handler",
               {integer("initial_level", "-1", -1, 255, "-1: the top level (r_o), conservative; 0: r_i"),
                integer("roll_steps_per_level", "1", 1, 18, "quantised Myo roll steps (0..18) per level"),
                boolean("invert_roll", "false", "false: rolling to a higher roll value lowers r_s")}});
  t.push_back({"feedback_generator",
               {positive("period", "3.0", 600, "s", "between cues while a condition holds (thesis 3.3.3)"),
                integer("intensity", "255", 1, 255, "peak PWM duty of a cue"),
                positive("tick_hz", "20", 1000, "Hz", "scheduler rate"),
                ParamSpec{"cue_codes",
                          K::IntList,
                          "[1, 4, 5, 7]",
                          1,
                          255,
                          false,
                          "",
                          "warning codes felt (help request, state lost, device lost, collision)",
                          {}}}});
  t.push_back({"task_manager",
               {positive("hand_timeout", "0.5", 60, "s", "an older hand position cannot select a target"),
                ParamSpec{"hand_to_map.offset",
                          K::Vec2,
                          "[0.0, 0.0]",
                          -1e4,
                          1e4,
                          false,
                          "m",
                          "map = offset + scale * R(yaw) * hand",
                          {}},
                positive("hand_to_map.scale", "1.0", 1000, "", "hand units to metres"),
                real("hand_to_map.yaw", "0.0", -2 * M_PI, 2 * M_PI, "rad", "rotation of the hand frame")}});
  return t;
}
const std::vector<ParamTable>& tables() {
  static const std::vector<ParamTable> t = make_tables();
  return t;
}
}  // namespace

const ParamSpec* ParamTable::find(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

const ParamTable& param_table(const std::string& component) {
  for (const auto& t : tables())
    if (t.component == component) return t;
  throw std::out_of_range("no parameter table for '" + component + "'");
}

const std::vector<std::string>& param_components() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& t : tables()) v.push_back(t.component);
    return v;
  }();
  return names;
}

}  // namespace bilateral::app
