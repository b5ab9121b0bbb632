#include "bilateral_nodes/uav_sim_node.hpp"

#include <cmath>
#include <cstdio>

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace WC = bilateral_msgs::msg::Warning_Constants;

UavSimNode::UavSimNode(const app::Scenario& sc, const app::SimConfig& cfg, uint64_t seed, const Eigen::Vector3d& start,
                       Outputs out, Stamper stamp)
    : sc_(sc),
      cfg_(cfg),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      model_(std::make_unique<core::QuadrotorModel>(cfg.model, seed)),
      cmd_watch_(cfg.cmd_timeout) {
  model_->reset(start);
}

void UavSimNode::on_cmd_vel(const geometry_msgs::msg::Twist& c, double t) {
  cmd_ = app::from_twist(c);
  cmd_watch_.feed(t);
}

void UavSimNode::tick(double t) {
  const core::TwistCommand c = cmd_watch_.fresh(t) ? cmd_ : core::TwistCommand{};  // stale: hover
  const int substeps = std::max(1, static_cast<int>(std::lround(cfg_.physics_rate_hz / cfg_.state_rate_hz)));
  const double dt = 1.0 / (cfg_.state_rate_hz * substeps);
  for (int k = 0; k < substeps; ++k) model_->step(c, dt, &sc_.map);
  out_.state(app::to_odometry(model_->state(), stamp_(t)));
  if (model_->crashed() && !crash_reported_) {
    crash_reported_ = true;
    const core::Vec2 where = model_->impact_position();
    char text[160];
    std::snprintf(text, sizeof text, "crash: the UAV touched an obstacle at %.2f m/s; motors off",
                  model_->impact_speed());
    LOG_ERROR("COLLISION at (" << where.x() << ", " << where.y() << ") at " << model_->impact_speed()
                               << " m/s: crashed, motors off");
    auto w = app::make_warning(WC::COLLISION, WC::SEVERITY_ERROR, true, where, "uav_sim", text);
    w.header().stamp(stamp_(t));
    w.value(model_->impact_speed());
    out_.warning(w);
  }
}

}  // namespace bilateral::nodes
