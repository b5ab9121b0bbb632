// The topic contract, typed: one declaration per topic (ROS name, message type, QoS class,
// nominal rate, owner). Every component's publishers and subscribers are made from these
// (Publisher(node, topics::kState)), so a name, a type and a QoS can only be written once;
// contract_topics() (bilateral_topic, the recorder, replay, the docs) is built from the same
// list. Tools that handle topics outside the contract use the name-based constructors.
#pragma once
#include "bilateral_dds/qos_class.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {

template <class T>
struct Topic {
  using Type = T;
  const char* name;
  QosClass qos;
  const char* rate;       // for humans ("100 Hz", "event")
  const char* publisher;  // who owns it
  // Shared by every UAV of the domain: no namespace (--ns, a binder's prefix) prefixes it, as
  // ROS 2 leaves an absolute name alone. dds_topic_name() asks the contract.
  bool fleet_wide = false;
};

namespace topics {
using namespace bilateral_msgs::msg;
inline constexpr Topic<nav_msgs::msg::OccupancyGrid> kMap{"/map", QosClass::Latched, "on change", "path_generator"};
inline constexpr Topic<nav_msgs::msg::Odometry> kState{"/uav/state", QosClass::StateStream, "100 Hz",
                                                       "uav_sim / optitrack_driver"};
inline constexpr Topic<geometry_msgs::msg::PointStamped> kTarget{"/uav/target", QosClass::Latched, "event",
                                                                 "task_manager"};
inline constexpr Topic<nav_msgs::msg::Path> kPath{"/uav/path", QosClass::Latched, "event", "path_generator"};
inline constexpr Topic<SafetyDistance> kSafetyDistance{"/uav/safety_distance", QosClass::Latched, "event",
                                                       "parameter_handler"};
inline constexpr Topic<Setpoint> kSetpoint{"/uav/setpoint", QosClass::CommandStream, "50 Hz", "setpoint_selector"};
inline constexpr Topic<Warning> kWarning{"/uav/warning", QosClass::Event, "event", "any"};
inline constexpr Topic<geometry_msgs::msg::Twist> kCmdVel{"/uav/cmd_vel", QosClass::CommandStream, "50 Hz",
                                                          "position_controller"};
inline constexpr Topic<DroneStatus> kDroneStatus{"/uav/drone_status", QosClass::CommandStream, "15 Hz",
                                                 "ardrone_driver"};
inline constexpr Topic<FlightCommand> kFlightCommand{"/uav/flight_command", QosClass::EventKeepAll, "event",
                                                     "gui / operator / any"};
inline constexpr Topic<geometry_msgs::msg::PointStamped> kRightHand{"/operator/right_hand", QosClass::StateStream,
                                                                    "100 Hz", "xsens_driver / operator_sim"};
inline constexpr Topic<geometry_msgs::msg::PoseStamped> kRightHandPose{
    "/operator/right_hand_pose", QosClass::StateStream, "100 Hz", "xsens_driver (position and orientation)"};
inline constexpr Topic<MyoState> kMyo{"/operator/myo", QosClass::CommandStream, "10 Hz", "myo_driver / operator_sim"};
inline constexpr Topic<Gesture> kGesture{"/operator/gesture", QosClass::EventKeepAll, "event",
                                         "myo_driver / operator_sim"};
inline constexpr Topic<HapticCue> kHaptic{"/operator/haptic", QosClass::Event, "event", "feedback_generator"};
inline constexpr Topic<geometry_msgs::msg::PointStamped> kSelectTarget{"/operator/select_target", QosClass::Event,
                                                                       "event", "gui / operator_sim"};
// A fleet's operator station (supervision_router): which UAV the one suit, Myo and armband
// serve, and the GUI's request to change it. The station's own topics: fleet-wide, a node bound
// under a UAV's namespace (the simulated supervisor's) reads the station's one choice.
inline constexpr Topic<SupervisedUav> kSupervised{"/operator/supervised", QosClass::Latched, "on change",
                                                  "supervision_router", true};
inline constexpr Topic<SupervisedUav> kSupervise{"/operator/supervise", QosClass::Event, "event", "gui", true};
// The fleet's shared topic: each UAV's planner publishes where its UAV is (its state, at
// path_generator.fleet_rate_hz) and keeps apart from the others.
inline constexpr Topic<FleetPosition> kFleetPosition{"/fleet/position", QosClass::StateStream, "50 Hz",
                                                     "path_generator", true};
// ROS 2's own: every node's parameter changes (rcl_interfaces), as `ros2 bag record -a` keeps it.
inline constexpr Topic<rcl_interfaces::msg::ParameterEvent> kParameterEvents{"/parameter_events", QosClass::Event,
                                                                             "on change", "every node with parameters"};

/// Calls f(topic) for every topic of the contract, in the order of docs/dds.md.
template <class F>
void for_each(F&& f) {
  f(kMap);
  f(kState);
  f(kTarget);
  f(kPath);
  f(kSafetyDistance);
  f(kSetpoint);
  f(kWarning);
  f(kCmdVel);
  f(kDroneStatus);
  f(kFlightCommand);
  f(kRightHand);
  f(kRightHandPose);
  f(kMyo);
  f(kGesture);
  f(kHaptic);
  f(kSelectTarget);
  f(kSupervised);
  f(kSupervise);
  f(kFleetPosition);
  f(kParameterEvents);
}
}  // namespace topics

}  // namespace bilateral::dds
