// A component's parameters on its ROS 2 parameter services (ros2 param, bilateral_topic param):
// the resolved values of its table (file, then --param), every one readable and described with
// its range; the dynamic ones settable while it runs, checked by the table's own check (the one
// range check) and applied by the shell's apply function at once.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bilateral_dds/parameter_server.hpp"

namespace bilateral::app {

/// Applies one checked value of a dynamic parameter to the node (under the shell's node lock).
using ApplyParameter = std::function<void(const std::string& key, const rcl_interfaces::msg::ParameterValue& value)>;

/// config_file and overrides as the component loaded them; apply may be empty (nothing dynamic).
std::unique_ptr<dds::ParameterServer> serve_parameters(dds::Node& node, const std::string& component,
                                                       const std::string& config_file,
                                                       const std::vector<std::string>& overrides,
                                                       ApplyParameter apply = {});

}  // namespace bilateral::app
