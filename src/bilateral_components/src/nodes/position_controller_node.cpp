#include "bilateral_nodes/position_controller_node.hpp"

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {

PositionControllerNode::PositionControllerNode(const app::ControllerConfig& cfg, const core::ObstacleMap* map,
                                               Outputs out)
    : cfg_(cfg),
      map_(map),
      out_(std::move(out)),
      pc_(std::make_unique<core::PositionController>(cfg.params)),
      setpoint_watch_(cfg.timeout),
      state_watch_(cfg.timeout) {}

void PositionControllerNode::command(double t) {
  last_cmd_t_ = t;
  const std::optional<core::TravelAhead> ahead = travel_ahead();
  const core::TwistCommand cmd = pc_->compute(*x_sp_, *state_, d_obs_ - cfg_.uav_radius, ahead ? &*ahead : nullptr);
  hovering_ = cmd.is_hover();
  out_.cmd_vel(app::to_twist(cmd));
}

std::optional<core::TravelAhead> PositionControllerNode::travel_ahead() const {
  if (!map_) return std::nullopt;
  return core::travel_ahead(*map_, *state_, cfg_.r_i, pc_->params());
}

void PositionControllerNode::on_setpoint(const bilateral_msgs::msg::Setpoint& s, double t) {
  setpoint_watch_.feed(t);
  x_sp_ = app::vec2(s.x_sp());  // hover = hold x_sp: the selector gives the hold point
  d_obs_ = s.d_obs();           // the clearance the selector measured (for the gains)
  if (cfg_.on_setpoint && state_ && state_watch_.fresh(t)) command(t);
}

void PositionControllerNode::on_state(const nav_msgs::msg::Odometry& o, double t) {
  state_ = app::from_odometry(o);
  state_watch_.feed(t);
  // A 2 ms slack keeps a 100 Hz stream at exactly every second sample despite jitter.
  const double period = 1.0 / cfg_.rate_hz;
  if (!cfg_.on_setpoint && x_sp_ && setpoint_watch_.fresh(t) && t - last_cmd_t_ >= period - 0.002) command(t);
}

void PositionControllerNode::tick(double t) {
  if (setpoint_watch_.fresh(t) && state_watch_.fresh(t)) return;
  if (!hovering_) LOG_WARN("setpoint or state older than " << cfg_.timeout << " s: hover");
  hovering_ = true;
  out_.cmd_vel(app::to_twist(core::TwistCommand{}));
}

bool PositionControllerNode::set_gain(const std::string& key, double value) {
  core::PositionControllerParams p = pc_->params();
  if (key == "kp")
    p.kp = value;
  else if (key == "kd")
    p.kd = value;
  else if (key == "kz")
    p.kz = value;
  else
    return false;
  pc_ = std::make_unique<core::PositionController>(p);
  return true;
}

}  // namespace bilateral::nodes
