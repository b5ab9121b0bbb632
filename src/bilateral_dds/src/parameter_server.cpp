#include "bilateral_dds/parameter_server.hpp"

#include "bilateral_dds/topics.hpp"

#include <chrono>

namespace bilateral::dds {
namespace srv = rcl_interfaces::srv;

std::string node_service_name(const std::string& ns, const std::string& node, const std::string& service) {
  return (ns.empty() || ns == "/" ? "" : ns) + "/" + node + "/" + service;
}

ParameterServer::ParameterServer(Node& node, std::vector<ParameterDecl> decls, ApplyParameters apply)
    : node_(node), set_(std::move(decls), std::move(apply)), events_(node, topics::kParameterEvents) {
  auto name = [&](const char* s) { return node_service_name(node.ros_namespace(), node.ros_node_name(), s); };
  get_ = std::make_unique<ServiceServer<srv::GetParameters_Request, srv::GetParameters_Response>>(
      node, name("get_parameters"), [this](const srv::GetParameters_Request& r) { return set_.get(r); });
  set_srv_ = std::make_unique<ServiceServer<srv::SetParameters_Request, srv::SetParameters_Response>>(
      node, name("set_parameters"), [this](const srv::SetParameters_Request& r) {
        std::vector<rcl_interfaces::msg::Parameter> changed;
        auto out = set_.set(r, &changed);
        if (!changed.empty()) announce(changed, false);
        return out;
      });
  atomic_ =
      std::make_unique<ServiceServer<srv::SetParametersAtomically_Request, srv::SetParametersAtomically_Response>>(
          node, name("set_parameters_atomically"), [this](const srv::SetParametersAtomically_Request& r) {
            std::vector<rcl_interfaces::msg::Parameter> changed;
            auto out = set_.set_atomically(r, &changed);
            if (!changed.empty()) announce(changed, false);
            return out;
          });
  list_ = std::make_unique<ServiceServer<srv::ListParameters_Request, srv::ListParameters_Response>>(
      node, name("list_parameters"), [this](const srv::ListParameters_Request& r) { return set_.list(r); });
  describe_ = std::make_unique<ServiceServer<srv::DescribeParameters_Request, srv::DescribeParameters_Response>>(
      node, name("describe_parameters"), [this](const srv::DescribeParameters_Request& r) { return set_.describe(r); });
  types_ = std::make_unique<ServiceServer<srv::GetParameterTypes_Request, srv::GetParameterTypes_Response>>(
      node, name("get_parameter_types"), [this](const srv::GetParameterTypes_Request& r) { return set_.types(r); });
  // The declared parameters as new_parameters, once a reader has matched (a recorder started
  // with the run, ros2 param echo), or after 2 s without one: /parameter_events is volatile, and
  // announced at once it would reach nobody that is still discovering this participant.
  initial_ = std::thread([this] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (events_.counters().matched == 0 && std::chrono::steady_clock::now() < end && !stop_)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!stop_) announce(set_.all(), true);
  });
}

ParameterServer::~ParameterServer() {
  stop_ = true;
  if (initial_.joinable()) initial_.join();
}

void ParameterServer::announce(const std::vector<rcl_interfaces::msg::Parameter>& ps, bool is_new) {
  std::lock_guard<std::mutex> l(announce_mutex_);
  rcl_interfaces::msg::ParameterEvent e;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  builtin_interfaces::msg::Time stamp;
  stamp.sec(static_cast<int32_t>(ns / 1000000000));
  stamp.nanosec(static_cast<uint32_t>(ns % 1000000000));
  e.stamp(stamp);
  e.node((node_.ros_namespace() == "/" ? "" : node_.ros_namespace()) + "/" + node_.ros_node_name());
  if (is_new)
    e.new_parameters(ps);
  else
    e.changed_parameters(ps);
  events_.publish(e);
}

}  // namespace bilateral::dds
