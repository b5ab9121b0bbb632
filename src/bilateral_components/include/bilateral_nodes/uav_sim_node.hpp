// uav_sim's behaviour: /uav/cmd_vel -> the quadrotor model (crash physics) -> /uav/state at
// state_rate_hz from tick(); hover while the last command is older than cmd_timeout; one
// COLLISION warning (with the impact speed) when the model crashes.
#pragma once
#include <memory>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class UavSimNode {
 public:
  static constexpr const char* kName = "uav_sim";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kState, &Outputs::state);
    b.output(topics::kWarning, &Outputs::warning);
    b.input(topics::kCmdVel, &UavSimNode::on_cmd_vel);
    b.tick(&UavSimNode::tick);
  }
  struct Outputs {
    Output<nav_msgs::msg::Odometry> state;
    Output<bilateral_msgs::msg::Warning> warning;
  };
  /// seed: of the model's disturbances; start: where the UAV is at t = 0.
  UavSimNode(const app::Scenario& sc, const app::SimConfig& cfg, uint64_t seed, const Eigen::Vector3d& start,
             Outputs out, Stamper stamp);

  void on_cmd_vel(const geometry_msgs::msg::Twist& c, double t);
  /// One state period: the model stepped by 1 / state_rate_hz, the state published.
  void tick(double t);
  double tick_period() const { return 1.0 / cfg_.state_rate_hz; }
  const core::QuadrotorModel& model() const { return *model_; }

 private:
  const app::Scenario& sc_;
  const app::SimConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  std::unique_ptr<core::QuadrotorModel> model_;
  core::StreamWatchdog cmd_watch_;
  core::TwistCommand cmd_;
  bool crash_reported_ = false;
};

}  // namespace bilateral::nodes
