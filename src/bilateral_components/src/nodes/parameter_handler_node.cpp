#include "bilateral_nodes/parameter_handler_node.hpp"

#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {
namespace SC = bilateral_msgs::msg::SafetyDistance_Constants;

ParameterHandlerNode::ParameterHandlerNode(const app::ParameterHandlerConfig& cfg, Outputs out, Stamper stamp)
    : cfg_(cfg), out_(std::move(out)), stamp_(std::move(stamp)), ph_(cfg.params) {}

void ParameterHandlerNode::publish(uint8_t source, const std::string& by, double t) {
  bilateral_msgs::msg::SafetyDistance s;
  s.header().frame_id("map");
  s.header().stamp(stamp_(t));
  s.r_s(ph_.r_s());
  s.r_i(cfg_.params.r_i);
  s.r_o(cfg_.params.r_o);
  s.level(static_cast<uint8_t>(ph_.level()));
  s.level_count(static_cast<uint8_t>(cfg_.params.levels));
  s.source(source);
  s.set_by(by);
  out_.safety_distance(s);
  LOG_INFO("r_s = " << ph_.r_s() << " m (level " << ph_.level() << ")");
}

void ParameterHandlerNode::start(double t) { publish(SC::SOURCE_DEFAULT, "parameter_handler", t); }

void ParameterHandlerNode::on_myo(const bilateral_msgs::msg::MyoState& s, double t) {
  last_roll_ = s.roll();
  if (ph_.on_myo(static_cast<core::Pose>(s.pose()), s.roll())) publish(SC::SOURCE_GESTURE, "myo", t);
}

void ParameterHandlerNode::on_gesture(const bilateral_msgs::msg::Gesture& g, double t) {
  if (ph_.on_myo(static_cast<core::Pose>(g.gesture()), last_roll_)) publish(SC::SOURCE_GESTURE, g.source(), t);
}

}  // namespace bilateral::nodes
