#include "bilateral_dds/contract.hpp"

#include <cctype>
#include <stdexcept>

namespace bilateral::dds {

const std::vector<ContractTopic>& contract_topics() {
  static const std::vector<ContractTopic> topics = {
      {"/map", "nav_msgs/msg/OccupancyGrid", QosClass::Latched, "on change", "path_generator"},
      {"/uav/state", "nav_msgs/msg/Odometry", QosClass::StateStream, "100 Hz", "uav_sim / optitrack_driver"},
      {"/uav/target", "geometry_msgs/msg/PointStamped", QosClass::Latched, "event", "task_manager"},
      {"/uav/path", "nav_msgs/msg/Path", QosClass::Latched, "event", "path_generator"},
      {"/uav/safety_distance", "bilateral_msgs/msg/SafetyDistance", QosClass::Latched, "event", "parameter_handler"},
      {"/uav/setpoint", "bilateral_msgs/msg/Setpoint", QosClass::CommandStream, "50 Hz", "setpoint_selector"},
      {"/uav/warning", "bilateral_msgs/msg/Warning", QosClass::Event, "event", "any"},
      {"/uav/cmd_vel", "geometry_msgs/msg/Twist", QosClass::CommandStream, "50 Hz", "position_controller"},
      {"/uav/drone_status", "bilateral_msgs/msg/DroneStatus", QosClass::CommandStream, "15 Hz", "ardrone_driver"},
      {"/uav/flight_command", "bilateral_msgs/msg/FlightCommand", QosClass::EventKeepAll, "event",
       "gui / operator / any"},
      {"/operator/right_hand", "geometry_msgs/msg/PointStamped", QosClass::StateStream, "100 Hz",
       "xsens_driver / operator_sim"},
      {"/operator/right_hand_pose", "geometry_msgs/msg/PoseStamped", QosClass::StateStream, "100 Hz",
       "xsens_driver (position and orientation)"},
      {"/operator/myo", "bilateral_msgs/msg/MyoState", QosClass::CommandStream, "10 Hz", "myo_driver / operator_sim"},
      {"/operator/gesture", "bilateral_msgs/msg/Gesture", QosClass::EventKeepAll, "event", "myo_driver / operator_sim"},
      {"/operator/haptic", "bilateral_msgs/msg/HapticCue", QosClass::Event, "event", "feedback_generator"},
      {"/operator/select_target", "geometry_msgs/msg/PointStamped", QosClass::Event, "event", "gui / operator_sim"},
  };
  return topics;
}

const ContractTopic* find_contract_topic(const std::string& name) {
  const std::string n = (!name.empty() && name[0] != '/') ? "/" + name : name;
  for (const auto& t : contract_topics()) {
    if (t.name == n) return &t;
  }
  return nullptr;
}

std::string normalize_namespace(const std::string& ns) {
  std::string out = ns;
  while (!out.empty() && out.back() == '/') out.pop_back();
  if (out.empty()) return out;
  if (out[0] != '/') out = "/" + out;
  for (char c : out) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/')) {
      throw std::invalid_argument("namespace '" + ns + "' may contain only letters, digits, '_' and '/'");
    }
  }
  return out;
}

std::string dds_topic_name(const std::string& ns, const std::string& ros_name) {
  const std::string name = (!ros_name.empty() && ros_name[0] != '/') ? "/" + ros_name : ros_name;
  return "rt" + normalize_namespace(ns) + name;
}

}  // namespace bilateral::dds
