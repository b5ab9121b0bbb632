// position_controller's behaviour (paper IV): /uav/setpoint + /uav/state -> /uav/cmd_vel.
// trigger "setpoint" (the thesis's order): a command on each setpoint with the latest state;
// trigger "state": on state samples (at most rate_hz) with the latest setpoint. tick() is the
// watchdog: while the setpoint or the state is older than the timeout, the all-zero hover
// command at watchdog_hz. With a map, the overshoot prevention limits the speed along the
// direction of travel by the free way ahead (core::TravelAhead).
#pragma once
#include <limits>
#include <memory>
#include <optional>

#include "bilateral_app/params.hpp"
#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class PositionControllerNode {
 public:
  static constexpr const char* kName = "position_controller";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kCmdVel, &Outputs::cmd_vel);
    b.input(topics::kSetpoint, &PositionControllerNode::on_setpoint);
    b.input(topics::kState, &PositionControllerNode::on_state);
    b.tick(&PositionControllerNode::tick);
    for (const char* gain : {"kp", "kd", "kz"})
      b.parameter(gain, [gain](PositionControllerNode& n, double v) { n.set_gain(gain, v); });
  }
  struct Outputs {
    Output<geometry_msgs::msg::Twist> cmd_vel;
  };
  /// map: the scenario's obstacles, for the overshoot prevention (nullptr: no limit).
  PositionControllerNode(const app::ControllerConfig& cfg, const core::ObstacleMap* map, Outputs out);

  void on_setpoint(const bilateral_msgs::msg::Setpoint& s, double t);
  void on_state(const nav_msgs::msg::Odometry& o, double t);
  void tick(double t);
  double tick_period() const { return 1.0 / cfg_.watchdog_hz; }
  bool hovering() const { return hovering_; }
  /// A gain changed at run time (the kp, kd or kz parameter): the next command uses it.
  /// Returns false for any other key.
  bool set_gain(const std::string& key, double value);
  const core::PositionControllerParams& gains() const { return pc_->params(); }

 private:
  void command(double t);
  /// The free way along the direction of travel from the latest state (nothing without a map,
  /// with the limit off, or hovering still).
  std::optional<core::TravelAhead> travel_ahead() const;
  const app::ControllerConfig cfg_;
  const core::ObstacleMap* map_;
  Outputs out_;
  std::unique_ptr<core::PositionController> pc_;
  core::StreamWatchdog setpoint_watch_, state_watch_;
  std::optional<core::UavState> state_;
  std::optional<core::Vec2> x_sp_;
  double d_obs_ = std::numeric_limits<double>::infinity();  // of the latest setpoint
  double last_cmd_t_ = -1e9;
  bool hovering_ = true;
};

}  // namespace bilateral::nodes
