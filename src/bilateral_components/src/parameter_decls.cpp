// The parameter table as ROS 2 parameter declarations (rcl_interfaces, Jazzy): what the
// components' parameter services list, describe and get. The table stays the only place of a
// parameter's default, range, unit and description.
#include <cmath>
#include <limits>
#include <sstream>

#include "bilateral_app/param_table.hpp"
#include "rcl_interfaces/msg/ParameterType.h"

namespace bilateral::app {
namespace PT = rcl_interfaces::msg::ParameterType_Constants;

namespace {
uint8_t ros_type(ParamKind k) {
  switch (k) {
    case ParamKind::Real:
      return PT::PARAMETER_DOUBLE;
    case ParamKind::Integer:
      return PT::PARAMETER_INTEGER;
    case ParamKind::Boolean:
      return PT::PARAMETER_BOOL;
    case ParamKind::Text:
      return PT::PARAMETER_STRING;
    case ParamKind::Vec2:
      return PT::PARAMETER_DOUBLE_ARRAY;
    case ParamKind::IntList:
      return PT::PARAMETER_INTEGER_ARRAY;
  }
  return PT::PARAMETER_NOT_SET;
}
}  // namespace

std::vector<dds::ParameterDecl> parameter_decls(const ParamTable& table, const Params& values) {
  std::vector<dds::ParameterDecl> out;
  for (const auto& spec : table.params) {
    dds::ParameterDecl d;
    auto& desc = d.descriptor;
    desc.name(spec.key);
    desc.type(ros_type(spec.kind));
    desc.description(spec.description + (spec.unit.empty() ? "" : " [" + spec.unit + "]"));
    desc.read_only(!spec.dynamic);
    std::ostringstream constraints;
    if (!spec.choices.empty()) {
      constraints << "one of:";
      for (const auto& c : spec.choices) constraints << " " << c;
    }
    const bool bounded = std::isfinite(spec.min) || std::isfinite(spec.max);
    if (spec.kind == ParamKind::Real && bounded) {
      rcl_interfaces::msg::FloatingPointRange r;
      r.from_value(std::isfinite(spec.min) ? spec.min : -std::numeric_limits<double>::max());
      r.to_value(std::isfinite(spec.max) ? spec.max : std::numeric_limits<double>::max());
      r.step(0);
      desc.floating_point_range().push_back(r);
      if (spec.min_exclusive) constraints << "greater than " << spec.min;
    }
    if ((spec.kind == ParamKind::Integer || spec.kind == ParamKind::IntList) && bounded) {
      rcl_interfaces::msg::IntegerRange r;
      r.from_value(std::isfinite(spec.min) ? static_cast<int64_t>(spec.min) : std::numeric_limits<int64_t>::min());
      r.to_value(std::isfinite(spec.max) ? static_cast<int64_t>(spec.max) : std::numeric_limits<int64_t>::max());
      r.step(0);
      if (spec.kind == ParamKind::Integer) desc.integer_range().push_back(r);
    }
    desc.additional_constraints(constraints.str());
    auto& v = d.value;
    v.type(desc.type());
    switch (spec.kind) {
      case ParamKind::Real:
        v.double_value(values.real(spec.key));
        break;
      case ParamKind::Integer:
        v.integer_value(values.integer(spec.key));
        break;
      case ParamKind::Boolean:
        v.bool_value(values.boolean(spec.key));
        break;
      case ParamKind::Text:
        v.string_value(values.text(spec.key));
        break;
      case ParamKind::Vec2: {
        const auto p = values.vec2(spec.key);
        v.double_array_value({p.x(), p.y()});
        break;
      }
      case ParamKind::IntList:
        for (int x : values.int_list(spec.key)) v.integer_array_value().push_back(x);
        break;
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace bilateral::app
