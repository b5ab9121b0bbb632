// parameter_handler's behaviour (paper V): Myo samples (/operator/myo) and gesture events
// (/operator/gesture, reliable: a fist between two 10 Hz samples is not missed; they carry no
// roll, the last roll seen is used) -> /uav/safety_distance in discrete levels; the initial level
// at start().
#pragma once
#include <string>

#include "bilateral_app/params.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class ParameterHandlerNode {
 public:
  static constexpr const char* kName = "parameter_handler";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kSafetyDistance, &Outputs::safety_distance);
    b.startup(&ParameterHandlerNode::start);
    b.input(topics::kMyo, &ParameterHandlerNode::on_myo);
    b.input(topics::kGesture, &ParameterHandlerNode::on_gesture);
  }
  struct Outputs {
    Output<bilateral_msgs::msg::SafetyDistance> safety_distance;
  };
  ParameterHandlerNode(const app::ParameterHandlerConfig& cfg, Outputs out, Stamper stamp);

  void start(double t);
  void on_myo(const bilateral_msgs::msg::MyoState& s, double t);
  void on_gesture(const bilateral_msgs::msg::Gesture& g, double t);
  const core::ParameterHandler& handler() const { return ph_; }

 private:
  void publish(uint8_t source, const std::string& by, double t);
  const app::ParameterHandlerConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  core::ParameterHandler ph_;
  int last_roll_ = 9;
};

}  // namespace bilateral::nodes
