// Every component's parameters: key, kind, default, range, unit, description. A parameter of the
// core comes from its declaration there (bilateral_core/param_decl.hpp), the components' own
// (rates, timeouts, triggers) are declared here; either way once. The parameter files in
// config/components set values; docs/components.md's tables are generated from these by
// bilateral_params.
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "bilateral_app/param_table.hpp"
#include "bilateral_core/astar.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_core/simulated_operator.hpp"
#include "bilateral_core/travel_weight.hpp"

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
       {spec_from(core::weight_decl::alpha), spec_from(core::weight_decl::beta), spec_from(core::astar_decl::chi),
        text("rs_mode", core::to_string(core::RsMode::AwareOfLimits), {"aware", "influenced", "ignoring"},
             "Fig. 7: planning aware of r_i, r_o; influenced by r_s (re-plans on r_s); ignoring r_s"),
        spec_from(core::astar_decl::allow_corner_cutting),
        positive("flight_height", "1.0", 10, "m", "z of the published path"),
        positive("fleet_rate_hz", "50", 1000, "Hz", "this UAV's position on /fleet/position at most this often"),
        boolean("keep_apart", "true",
                "plan around the fleet's other UAVs (/fleet/position: a disc of their radius at their position); "
                "hold where the way is blocked by one"),
        positive("fleet_timeout", "0.5", 10, "s", "an other UAV not heard of for this long is no obstacle"),
        real("fleet_margin", "0", 0, 1, "m",
             "the other UAVs' discs are planned around this much wider than their radius (room for the disturbance)"),
        positive("fleet_replan_distance", "0.1", 10, "m",
                 "an other UAV moved this far since the last plan: plan again"),
        positive("fleet_replan_hz", "10", 100, "Hz", "plans for the fleet's moves at most this often"),
        real("fleet_lookahead", "1.0", 0, 10, "s",
             "a UAV with the right of way (the lower namespace number) is kept apart from along where it goes "
             "within this time (its velocity); 0: only where it is"),
        positive("fleet_retreat", "1.0", 4, "m",
                 "holding in the way of a higher UAV that holds too (for 1 s), back off this far along the way it "
                 "came")}});
  namespace sd = core::selector_decl;
  t.push_back({"setpoint_selector",
               {positive("rate_hz", "50", 1000, "Hz",
                         "setpoint rate (computed on the state sample that makes it due, counted on the state stamps)"),
                dynamic(spec_from(sd::r_max)), spec_from(sd::target_tolerance), spec_from(sd::blocked_time),
                spec_from(sd::progress_epsilon), spec_from(sd::help_repeat_period), spec_from(sd::help_clear_distance),
                spec_from(sd::relocation_margin),
                positive("state_timeout", "0.07", 10, "s",
                         "without /uav/state before hovering with STATE_LOST (7 samples of the 100 Hz stream)"),
                boolean("breach_warnings", "true", "publish SAFETY_DISTANCE_BREACHED when d_obs(x_c) < r_s"),
                boolean("keep_apart", "true",
                        "the fleet's other UAVs (/fleet/position, a disc of their radius) are obstacles of the line "
                        "of sight and the relocation"),
                positive("fleet_timeout", "0.5", 10, "s", "an other UAV not heard of for this long is no obstacle")}});
  namespace cd = core::controller_decl;
  t.push_back({"position_controller",
               {dynamic(spec_from(cd::kp)), dynamic(spec_from(cd::kd)), spec_from(cd::euler_angle_max),
                spec_from(cd::altitude), dynamic(spec_from(cd::kz)), spec_from(cd::vz_max), spec_from(cd::yaw_ref),
                spec_from(cd::k_yaw), spec_from(cd::yaw_rate_max), spec_from(cd::gust_accel), spec_from(cd::kp_max),
                spec_from(cd::approach_limit), spec_from(cd::stop_latency),
                text("trigger", "setpoint", {"setpoint", "state"},
                     "setpoint: cmd_vel on each setpoint (the thesis's order); state: on a state sample"),
                positive("rate_hz", "50", 1000, "Hz", "trigger state: at most this often"),
                positive("timeout", "0.08", 10, "s", "without setpoint or state before commanding hover"),
                positive("watchdog_hz", "50", 1000, "Hz", "rate of the hover watchdog"),
                integer("start_readers", "0", 0, 64,
                        "the first /uav/cmd_vel waits until it has this many readers, so a recording misses no "
                        "command (node_replay); 0: at once")}});
  namespace qd = core::quadrotor_decl;
  t.push_back({"uav_sim",
               {positive("state_rate_hz", "100", 1000, "Hz", "/uav/state rate"),
                positive("physics_rate_hz", "200", 10000, "Hz",
                         "model integration rate, at least state_rate_hz and 2 / (shortest model time constant): 13.3 "
                         "Hz by default"),
                positive("cmd_timeout", "0.1", 10, "s", "without /uav/cmd_vel before the drone hovers by itself"),
                integer("start_readers", "0", 0, 64,
                        "the model's clock starts once /uav/state has this many readers, so a recording misses "
                        "no sample (node_replay); 0: at once"),
                spec_from(qd::euler_angle_max, "model."), spec_from(qd::tau_tilt, "model."),
                spec_from(qd::drag, "model."), spec_from(qd::vz_max, "model."), spec_from(qd::tau_vz, "model."),
                spec_from(qd::yaw_rate_max, "model."), spec_from(qd::tau_yaw, "model."),
                spec_from(qd::hover_gain, "model."), spec_from(qd::disturbance_sigma, "model."),
                spec_from(qd::disturbance_tau, "model."), spec_from(qd::disturbance_intensity, "model."),
                spec_from(qd::wall_gain, "model."), spec_from(qd::wall_length, "model.")}});
  namespace od = core::operator_decl;
  t.push_back({"operator_sim",
               {spec_from(od::reaction_time_attentive), spec_from(od::reaction_time_slow), spec_from(od::step_interval),
                real("start_delay", "1.5", 0, 600, "s", "before the first target (discovery)"),
                real("next_target_delay", "1.0", 0, 600, "s", "after TARGET_REACHED before the next target"),
                positive("confirm_timeout", "2.0", 60, "s",
                         "without /uav/target after a selection before selecting it again (a lost event)"),
                text("target_input", "gesture", {"gesture", "click"},
                     "hand + fingers-spread, or a click on /operator/select_target"),
                spec_from(od::min_level), spec_from(od::moved_on), spec_from(od::raise_distance),
                positive("myo_rate_hz", "10", 100, "Hz", "the Myo's sample rate (the streamer's poll)"),
                positive("hand_rate_hz", "100", 1000, "Hz", "the suit's hand rate, also the decision cycle")}});
  t.push_back({"parameter_handler",
               {spec_from(core::handler_decl::initial_level), spec_from(core::handler_decl::roll_steps_per_level),
                spec_from(core::handler_decl::invert_roll)}});
  t.push_back({"feedback_generator",
               {spec_from(core::haptic_decl::period), spec_from(core::haptic_decl::intensity),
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
               {spec_from(core::task_decl::hand_timeout),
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
// Tables registered by other packages (the drivers'); deque: references stay valid.
std::mutex registered_mutex;
std::deque<ParamTable>& registered() {
  static std::deque<ParamTable> r;
  return r;
}
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

ParamSpec spec_from(const core::ParamDecl& d, const std::string& prefix) {
  return ParamSpec{prefix + d.key,
                   d.integer ? K::Integer : K::Real,
                   number_text(d.default_value),
                   d.min,
                   d.max,
                   d.min_open,
                   d.unit,
                   d.description,
                   {}};
}
ParamSpec spec_from(const core::FlagDecl& d) {
  return ParamSpec{d.key, K::Boolean, d.default_value ? "true" : "false", -kInf, kInf, false, "", d.description, {}};
}
ParamSpec spec_from(const core::TextDecl& d) {
  std::vector<std::string> choices;
  std::string c = d.choices;
  for (std::size_t at = 0; !c.empty() && at <= c.size();) {
    const std::size_t bar = c.find('|', at);
    choices.push_back(c.substr(at, bar == std::string::npos ? std::string::npos : bar - at));
    if (bar == std::string::npos) break;
    at = bar + 1;
  }
  // A default of "" (e.g. no multicast group) must stay a string, not YAML's null.
  const std::string def = *d.default_value ? d.default_value : "''";
  return ParamSpec{d.key, K::Text, def, -kInf, kInf, false, "", d.description, choices};
}

void register_param_table(ParamTable table) {
  std::lock_guard<std::mutex> l(registered_mutex);
  for (const auto& t : tables())
    if (t.component == table.component) return;
  for (const auto& t : registered())
    if (t.component == table.component) return;
  registered().push_back(std::move(table));
}

const ParamSpec* ParamTable::find(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

const ParamTable& param_table(const std::string& component) {
  for (const auto& t : tables())
    if (t.component == component) return t;
  std::lock_guard<std::mutex> l(registered_mutex);
  for (const auto& t : registered())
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
