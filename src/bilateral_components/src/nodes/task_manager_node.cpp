#include "bilateral_nodes/task_manager_node.hpp"

#include <cmath>

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {

TaskManagerNode::TaskManagerNode(const app::TaskManagerConfig& cfg, Outputs out, Stamper stamp)
    : cfg_(cfg), out_(std::move(out)), stamp_(std::move(stamp)), tm_(cfg.params) {}

core::Vec2 TaskManagerNode::to_map(const core::Vec2& h) const {
  const double c = std::cos(cfg_.hand_yaw), s = std::sin(cfg_.hand_yaw);
  return cfg_.hand_offset + cfg_.hand_scale * core::Vec2(c * h.x() - s * h.y(), s * h.x() + c * h.y());
}

void TaskManagerNode::publish(const core::Vec2& x_t, const char* how, double t) {
  geometry_msgs::msg::PointStamped ps;
  ps.header().frame_id("map");
  ps.header().stamp(stamp_(t));
  ps.point(app::point(x_t));
  ++targets_;
  out_.target(ps);
  LOG_INFO("target (" << x_t.x() << ", " << x_t.y() << ") from " << how);
}

void TaskManagerNode::on_hand(const geometry_msgs::msg::PointStamped& h, double t) {
  tm_.on_hand(to_map(app::vec2(h.point())), t);
}

void TaskManagerNode::on_gesture(const bilateral_msgs::msg::Gesture& g, double t) {
  if (const auto x_t = tm_.on_gesture(static_cast<core::Pose>(g.gesture()), t)) {
    publish(*x_t, "hand + fingers-spread", t);
  } else if (g.gesture() == static_cast<uint8_t>(core::Pose::FingersSpread)) {
    LOG_WARN("fingers-spread without a fresh hand position: no target");
  }
}

void TaskManagerNode::on_click(const geometry_msgs::msg::PointStamped& c, double t) {
  if (const auto x_t = tm_.on_click(app::vec2(c.point()), t)) publish(*x_t, "click", t);
}

}  // namespace bilateral::nodes
