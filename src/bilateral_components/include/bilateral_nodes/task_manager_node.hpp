// task_manager's behaviour (paper II, single task): the right hand (map frame through
// hand_to_map) + fingers-spread, or a GUI click -> /uav/target.
#pragma once
#include "bilateral_app/params.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class TaskManagerNode {
 public:
  static constexpr const char* kName = "task_manager";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kTarget, &Outputs::target);
    b.input(topics::kRightHand, &TaskManagerNode::on_hand);
    b.input(topics::kGesture, &TaskManagerNode::on_gesture);
    b.input(topics::kSelectTarget, &TaskManagerNode::on_click);
  }
  struct Outputs {
    Output<geometry_msgs::msg::PointStamped> target;
  };
  TaskManagerNode(const app::TaskManagerConfig& cfg, Outputs out, Stamper stamp);

  void on_hand(const geometry_msgs::msg::PointStamped& h, double t);
  void on_gesture(const bilateral_msgs::msg::Gesture& g, double t);
  void on_click(const geometry_msgs::msg::PointStamped& c, double t);
  int targets() const { return targets_; }

 private:
  core::Vec2 to_map(const core::Vec2& hand) const;
  void publish(const core::Vec2& x_t, const char* how, double t);
  const app::TaskManagerConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  core::TaskManager tm_;
  int targets_ = 0;
};

}  // namespace bilateral::nodes
