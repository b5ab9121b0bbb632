// The topic contract (docs/dds.md) as data, built from the typed declarations of topics.hpp:
// every ROS topic name with its type and QoS class, for the command-line tool, the recorder and
// replay, which handle the topics by name.
#pragma once
#include <string>
#include <vector>

#include "bilateral_dds/qos.hpp"

namespace bilateral::dds {

struct ContractTopic {
  std::string name;  // ROS 2 topic name, e.g. "/uav/state" (before the namespace)
  std::string type;  // ROS 2 type, e.g. "nav_msgs/msg/Odometry"
  QosClass qos;
  std::string rate;         // nominal rate, for humans ("100 Hz", "event")
  std::string publisher;    // component that owns the topic
  bool fleet_wide = false;  // shared by every UAV: never namespaced (/fleet/position)
};

const std::vector<ContractTopic>& contract_topics();
/// Looks a topic up by ROS name (with or without a leading '/'); nullptr if not in the contract.
const ContractTopic* find_contract_topic(const std::string& name);

/// ROS 2 topic name -> DDS topic name: "rt" + namespace + name (rmw_fastrtps convention).
/// ns is "" or "/name" (a leading '/' is added, a trailing one removed). A fleet-wide topic of
/// the contract takes no namespace.
bool fleet_wide_topic(const std::string& ros_name);
std::string dds_topic_name(const std::string& ns, const std::string& ros_name);
/// Normalises a namespace; throws std::invalid_argument on characters ROS 2 does not allow.
std::string normalize_namespace(const std::string& ns);

}  // namespace bilateral::dds
