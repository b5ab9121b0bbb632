// setpoint_selector's behaviour (paper IV-A): /uav/state, /uav/path, /uav/safety_distance ->
// /uav/setpoint (rate_hz, on every second sample of a 100 Hz state stream, counted on the
// stream's stamps; one more on each path and r_s change) and /uav/warning (help
// requests, breaches, target reached, refused r_s naming its writer, state loss). On state loss
// (no sample for state_timeout) it holds the last position: hover setpoints at rate_hz from
// tick() and one STATE_LOST warning; the core is not stepped on stale state.
// A fleet (keep_apart): the other UAVs' discs (/fleet/position) are obstacles of its line of
// sight and its relocation too, so a setpoint never cuts through another UAV the path goes
// around, and one coming too close is a breach of r_s.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class SetpointSelectorNode {
 public:
  static constexpr const char* kName = "setpoint_selector";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kSetpoint, &Outputs::setpoint);
    b.output(topics::kWarning, &Outputs::warning);
    b.input(topics::kPath, &SetpointSelectorNode::on_path);
    b.input(topics::kSafetyDistance, &SetpointSelectorNode::on_safety_distance);
    b.input(topics::kState, &SetpointSelectorNode::on_state);
    b.input(topics::kFleetPosition, &SetpointSelectorNode::on_fleet_position);
    b.tick(&SetpointSelectorNode::tick);
    b.parameter("r_max", &SetpointSelectorNode::set_r_max);
  }
  struct Outputs {
    Output<bilateral_msgs::msg::Setpoint> setpoint;
    Output<bilateral_msgs::msg::Warning> warning;
  };
  /// uav: this UAV's name on /fleet/position (its namespace, "/" without one).
  SetpointSelectorNode(const app::Scenario& sc, const app::SelectorConfig& cfg, Outputs out, Stamper stamp,
                       std::string uav = "/");

  void on_state(const nav_msgs::msg::Odometry& o, double t);
  void on_path(const nav_msgs::msg::Path& p, double t);
  /// writer: who sent it (the DDS writer's GUID live), named in a refusal.
  void on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, const std::string& writer, double t);
  void on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t);
  /// The other UAVs in its map now.
  std::size_t uavs_in_map() const { return in_map_.size(); }
  /// The state watchdog, every tick_period().
  void tick(double t);
  double tick_period() const { return period_; }

  const core::SetpointSelector& selector() const { return sel_; }
  /// R_max changed at run time (the r_max parameter): the next setpoint already uses it.
  void set_r_max(double r_max) { sel_.set_r_max(r_max); }
  bool state_lost() const { return watchdog_.lost(); }

 private:
  void select(double t);
  /// The map again when the fleet moved (someone came, went, or moved 2 cm).
  void update_fleet_map(double t);
  void warn(uint8_t code, uint8_t severity, bool active, const core::Vec2& where, const std::string& text, double t);
  const app::SelectorConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  core::SetpointSelector sel_;
  core::StreamWatchdog watchdog_;
  std::optional<core::Vec2> x_c_;
  double z_ = 1.0;
  // The state stamp (or arrival time) of the last sample selected on; a path or r_s change
  // selects in between without moving it.
  double last_selected_pace_ = -1e18;
  double period_;
  // The fleet.
  const app::Scenario& sc_;
  const std::string uav_, room_;
  struct OtherUav {
    core::Vec2 at;
    double radius, t;
  };
  std::map<std::string, OtherUav> others_;
  std::map<std::string, core::Vec2> in_map_;
  std::unique_ptr<core::ObstacleMap> fleet_map_;
};

}  // namespace bilateral::nodes
