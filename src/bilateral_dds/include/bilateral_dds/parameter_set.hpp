// A node's parameters as ROS 2's parameter services see them (rcl_interfaces, Jazzy), without
// DDS: the declared parameters with their descriptors (type, description, range, read-only) and
// values, and the six services' answers (get, set, set atomically, list, describe, get types).
// A set is checked here against the descriptor (declared, not read-only, same type), then
// offered to the node's own apply function, which checks the value (its range lives in the
// node's parameter table, once) and refuses it with the reason or takes it at once; only
// accepted values change. ParameterServer puts this on DDS.
#pragma once
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "rcl_interfaces/msg/Parameter.h"
#include "rcl_interfaces/msg/ParameterDescriptor.h"
#include "rcl_interfaces/msg/ParameterType.h"
#include "rcl_interfaces/msg/SetParametersResult.h"
#include "rcl_interfaces/srv/DescribeParameters_Request.h"
#include "rcl_interfaces/srv/DescribeParameters_Response.h"
#include "rcl_interfaces/srv/GetParameterTypes_Request.h"
#include "rcl_interfaces/srv/GetParameterTypes_Response.h"
#include "rcl_interfaces/srv/GetParameters_Request.h"
#include "rcl_interfaces/srv/GetParameters_Response.h"
#include "rcl_interfaces/srv/ListParameters_Request.h"
#include "rcl_interfaces/srv/ListParameters_Response.h"
#include "rcl_interfaces/srv/SetParametersAtomically_Request.h"
#include "rcl_interfaces/srv/SetParametersAtomically_Response.h"
#include "rcl_interfaces/srv/SetParameters_Request.h"
#include "rcl_interfaces/srv/SetParameters_Response.h"

namespace bilateral::dds {

struct ParameterDecl {
  rcl_interfaces::msg::ParameterDescriptor descriptor;  // its name, type, ranges, read_only
  rcl_interfaces::msg::ParameterValue value;
};

/// "" to accept (the node has applied them), else the reason they are refused. Called with
/// the parameters of one request that passed the checks (all of them for an atomic set).
using ApplyParameters = std::function<std::string(const std::vector<rcl_interfaces::msg::Parameter>&)>;

/// The type's name as ros2 param prints it ("double", "integer", ...).
std::string parameter_type_name(uint8_t type);
/// A value as text ("0.4", "true", "[1, 2]").
std::string parameter_value_text(const rcl_interfaces::msg::ParameterValue& v);

class ParameterSet {
 public:
  ParameterSet(std::vector<ParameterDecl> decls, ApplyParameters apply);

  rcl_interfaces::srv::GetParameters_Response get(const rcl_interfaces::srv::GetParameters_Request& r) const;
  rcl_interfaces::srv::GetParameterTypes_Response types(const rcl_interfaces::srv::GetParameterTypes_Request& r) const;
  rcl_interfaces::srv::ListParameters_Response list(const rcl_interfaces::srv::ListParameters_Request& r) const;
  rcl_interfaces::srv::DescribeParameters_Response describe(
      const rcl_interfaces::srv::DescribeParameters_Request& r) const;
  /// Each parameter on its own; the accepted ones are appended to *changed.
  rcl_interfaces::srv::SetParameters_Response set(const rcl_interfaces::srv::SetParameters_Request& r,
                                                  std::vector<rcl_interfaces::msg::Parameter>* changed);
  /// All or none.
  rcl_interfaces::srv::SetParametersAtomically_Response set_atomically(
      const rcl_interfaces::srv::SetParametersAtomically_Request& r,
      std::vector<rcl_interfaces::msg::Parameter>* changed);

  /// Every declared parameter with its current value (for /parameter_events at start).
  std::vector<rcl_interfaces::msg::Parameter> all() const;

 private:
  const ParameterDecl* find(const std::string& name) const;
  /// "" when p may be set, else why not.
  std::string check(const rcl_interfaces::msg::Parameter& p) const;
  rcl_interfaces::msg::SetParametersResult apply(std::vector<rcl_interfaces::msg::Parameter> ps,
                                                 std::vector<rcl_interfaces::msg::Parameter>* changed);
  std::vector<ParameterDecl> decls_;
  ApplyParameters apply_;
  mutable std::mutex mutex_;
};

}  // namespace bilateral::dds
