#include "bilateral_dds/parameter_set.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bilateral::dds {
namespace PT = rcl_interfaces::msg::ParameterType_Constants;
using rcl_interfaces::msg::Parameter;
using rcl_interfaces::msg::ParameterValue;

std::string parameter_type_name(uint8_t type) {
  switch (type) {
    case PT::PARAMETER_BOOL:
      return "boolean";
    case PT::PARAMETER_INTEGER:
      return "integer";
    case PT::PARAMETER_DOUBLE:
      return "double";
    case PT::PARAMETER_STRING:
      return "string";
    case PT::PARAMETER_BYTE_ARRAY:
      return "byte array";
    case PT::PARAMETER_BOOL_ARRAY:
      return "boolean array";
    case PT::PARAMETER_INTEGER_ARRAY:
      return "integer array";
    case PT::PARAMETER_DOUBLE_ARRAY:
      return "double array";
    case PT::PARAMETER_STRING_ARRAY:
      return "string array";
    default:
      return "not set";
  }
}

std::string parameter_value_text(const ParameterValue& v) {
  std::ostringstream os;
  auto list = [&os](const auto& xs) {
    os << "[";
    for (std::size_t k = 0; k < xs.size(); ++k) os << (k ? ", " : "") << xs[k];
    os << "]";
  };
  switch (v.type()) {
    case PT::PARAMETER_BOOL:
      os << (v.bool_value() ? "true" : "false");
      break;
    case PT::PARAMETER_INTEGER:
      os << v.integer_value();
      break;
    case PT::PARAMETER_DOUBLE:
      os << v.double_value();
      break;
    case PT::PARAMETER_STRING:
      os << v.string_value();
      break;
    case PT::PARAMETER_INTEGER_ARRAY:
      list(v.integer_array_value());
      break;
    case PT::PARAMETER_DOUBLE_ARRAY:
      list(v.double_array_value());
      break;
    case PT::PARAMETER_STRING_ARRAY:
      list(v.string_array_value());
      break;
    default:
      os << "(" << parameter_type_name(v.type()) << ")";
  }
  return os.str();
}

ParameterSet::ParameterSet(std::vector<ParameterDecl> decls, ApplyParameters apply)
    : decls_(std::move(decls)), apply_(std::move(apply)) {
  std::sort(decls_.begin(), decls_.end(),
            [](const ParameterDecl& a, const ParameterDecl& b) { return a.descriptor.name() < b.descriptor.name(); });
}

const ParameterDecl* ParameterSet::find(const std::string& name) const {
  for (const auto& d : decls_)
    if (d.descriptor.name() == name) return &d;
  return nullptr;
}

rcl_interfaces::srv::GetParameters_Response ParameterSet::get(
    const rcl_interfaces::srv::GetParameters_Request& r) const {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::GetParameters_Response out;
  // As rclcpp's parameter service: a request naming an undeclared parameter gets no values.
  for (const auto& name : r.names())
    if (!find(name)) return out;
  for (const auto& name : r.names()) out.values().push_back(find(name)->value);
  return out;
}

rcl_interfaces::srv::GetParameterTypes_Response ParameterSet::types(
    const rcl_interfaces::srv::GetParameterTypes_Request& r) const {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::GetParameterTypes_Response out;
  for (const auto& name : r.names())
    if (!find(name)) return out;  // as rclcpp: no types for a request naming an undeclared one
  for (const auto& name : r.names()) out.types().push_back(find(name)->value.type());
  return out;
}

rcl_interfaces::srv::ListParameters_Response ParameterSet::list(
    const rcl_interfaces::srv::ListParameters_Request& r) const {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::ListParameters_Response out;
  for (const auto& d : decls_) {
    const std::string& name = d.descriptor.name();
    // rclcpp's rule: a name matches when it equals a prefix or lies under it ("prefix."), and,
    // with depth > 0, has fewer than depth separators below the prefix.
    bool match = r.prefixes().empty();
    std::size_t below = static_cast<std::size_t>(std::count(name.begin(), name.end(), '.'));
    for (const auto& p : r.prefixes()) {
      if (name == p || name.rfind(p + ".", 0) == 0) {
        match = true;
        below = static_cast<std::size_t>(std::count(name.begin() + static_cast<long>(p.size()), name.end(), '.'));
      }
    }
    if (!match || (r.depth() != 0 && below >= r.depth())) continue;
    out.result().names().push_back(name);
    const auto dot = name.rfind('.');
    if (dot != std::string::npos) {
      const std::string prefix = name.substr(0, dot);
      auto& ps = out.result().prefixes();
      if (std::find(ps.begin(), ps.end(), prefix) == ps.end()) ps.push_back(prefix);
    }
  }
  return out;
}

rcl_interfaces::srv::DescribeParameters_Response ParameterSet::describe(
    const rcl_interfaces::srv::DescribeParameters_Request& r) const {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::DescribeParameters_Response out;
  for (const auto& name : r.names())
    if (!find(name)) return out;  // as rclcpp: no descriptors for a request naming an undeclared one
  for (const auto& name : r.names()) out.descriptors().push_back(find(name)->descriptor);
  return out;
}

std::string ParameterSet::check(const Parameter& p) const {
  const auto* d = find(p.name());
  if (!d) return "parameter '" + p.name() + "' is not declared";
  const auto& desc = d->descriptor;
  if (desc.read_only())
    return "parameter '" + p.name() + "' is read-only: it is set at start (its parameter file or --param)";
  if (p.value().type() != desc.type())
    return "parameter '" + p.name() + "' is of type " + parameter_type_name(desc.type()) + ", not " +
           parameter_type_name(p.value().type());
  return "";
}

rcl_interfaces::msg::SetParametersResult ParameterSet::apply(std::vector<Parameter> ps,
                                                             std::vector<Parameter>* changed) {
  rcl_interfaces::msg::SetParametersResult result;
  // An integer for a double parameter is taken as that double (`ros2 param set ... r_max 1`
  // sends an integer; rclcpp would refuse the type, which helps nobody).
  for (auto& p : ps) {
    const auto* d = find(p.name());
    if (d && d->descriptor.type() == PT::PARAMETER_DOUBLE && p.value().type() == PT::PARAMETER_INTEGER) {
      auto v = p.value();
      v.type(PT::PARAMETER_DOUBLE);
      v.double_value(static_cast<double>(v.integer_value()));
      p.value(v);
    }
  }
  for (const auto& p : ps) {
    const std::string why = check(p);
    if (!why.empty()) {
      result.successful(false);
      result.reason(why);
      return result;
    }
  }
  const std::string why = apply_ ? apply_(ps) : "";
  if (!why.empty()) {
    result.successful(false);
    result.reason(why);
    return result;
  }
  for (const auto& p : ps) {
    for (auto& d : decls_)
      if (d.descriptor.name() == p.name()) d.value = p.value();
    if (changed) changed->push_back(p);
  }
  result.successful(true);
  return result;
}

rcl_interfaces::srv::SetParameters_Response ParameterSet::set(const rcl_interfaces::srv::SetParameters_Request& r,
                                                              std::vector<Parameter>* changed) {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::SetParameters_Response out;
  for (const auto& p : r.parameters()) out.results().push_back(apply({p}, changed));
  return out;
}

rcl_interfaces::srv::SetParametersAtomically_Response ParameterSet::set_atomically(
    const rcl_interfaces::srv::SetParametersAtomically_Request& r, std::vector<Parameter>* changed) {
  std::lock_guard<std::mutex> l(mutex_);
  rcl_interfaces::srv::SetParametersAtomically_Response out;
  out.result(apply(r.parameters(), changed));
  return out;
}

std::vector<Parameter> ParameterSet::all() const {
  std::lock_guard<std::mutex> l(mutex_);
  std::vector<Parameter> out;
  for (const auto& d : decls_) {
    Parameter p;
    p.name(d.descriptor.name());
    p.value(d.value);
    out.push_back(p);
  }
  return out;
}

}  // namespace bilateral::dds
