// A node's six ROS 2 parameter services (/<node>/get_parameters, set_parameters,
// set_parameters_atomically, list_parameters, describe_parameters, get_parameter_types) over a
// ParameterSet, matched as rmw_fastrtps matches services (service.hpp), and every change
// announced on /parameter_events (rcl_interfaces/msg/ParameterEvent: the declared parameters as
// new_parameters at start, each accepted set as changed_parameters). So `ros2 param list|get|
// set|describe` and `bilateral_topic param ...` reach every component.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "bilateral_dds/node.hpp"
#include "bilateral_dds/parameter_set.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/service.hpp"
#include "rcl_interfaces/msg/ParameterEvent.h"

namespace bilateral::dds {

/// The fully qualified name of one of a node's services: "/ns/node/srv" ("/node/srv" at "/").
std::string node_service_name(const std::string& ros_namespace, const std::string& node_name, const std::string& srv);

class ParameterServer {
 public:
  ParameterServer(Node& node, std::vector<ParameterDecl> decls, ApplyParameters apply);
  ~ParameterServer();
  ParameterServer(const ParameterServer&) = delete;
  ParameterServer& operator=(const ParameterServer&) = delete;
  const ParameterSet& parameters() const { return set_; }

 private:
  void announce(const std::vector<rcl_interfaces::msg::Parameter>& changed, bool is_new);
  Node& node_;
  ParameterSet set_;
  Publisher<rcl_interfaces::msg::ParameterEvent> events_;
  std::mutex announce_mutex_;
  std::atomic<bool> stop_{false};
  std::thread initial_;  // the start-up announcement, sent once a reader matched (at most 2 s)
  std::unique_ptr<
      ServiceServer<rcl_interfaces::srv::GetParameters_Request, rcl_interfaces::srv::GetParameters_Response>>
      get_;
  std::unique_ptr<
      ServiceServer<rcl_interfaces::srv::SetParameters_Request, rcl_interfaces::srv::SetParameters_Response>>
      set_srv_;
  std::unique_ptr<ServiceServer<rcl_interfaces::srv::SetParametersAtomically_Request,
                                rcl_interfaces::srv::SetParametersAtomically_Response>>
      atomic_;
  std::unique_ptr<
      ServiceServer<rcl_interfaces::srv::ListParameters_Request, rcl_interfaces::srv::ListParameters_Response>>
      list_;
  std::unique_ptr<
      ServiceServer<rcl_interfaces::srv::DescribeParameters_Request, rcl_interfaces::srv::DescribeParameters_Response>>
      describe_;
  std::unique_ptr<
      ServiceServer<rcl_interfaces::srv::GetParameterTypes_Request, rcl_interfaces::srv::GetParameterTypes_Response>>
      types_;
};

}  // namespace bilateral::dds
