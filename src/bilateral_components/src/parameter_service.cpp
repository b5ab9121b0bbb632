#include "bilateral_app/parameter_service.hpp"

#include <yaml-cpp/yaml.h>

#include "bilateral_app/param_table.hpp"
#include "bilateral_io/yaml_access.hpp"
#include "rcl_interfaces/msg/ParameterType.h"

namespace bilateral::app {
namespace PT = rcl_interfaces::msg::ParameterType_Constants;

namespace {
// A parameter value as the YAML node the table's check reads.
YAML::Node to_yaml(const rcl_interfaces::msg::ParameterValue& v) {
  YAML::Node n;
  switch (v.type()) {
    case PT::PARAMETER_BOOL:
      n = v.bool_value();
      break;
    case PT::PARAMETER_INTEGER:
      n = v.integer_value();
      break;
    case PT::PARAMETER_DOUBLE:
      n = v.double_value();
      break;
    case PT::PARAMETER_STRING:
      n = v.string_value();
      break;
    case PT::PARAMETER_INTEGER_ARRAY:
      for (auto x : v.integer_array_value()) n.push_back(x);
      break;
    case PT::PARAMETER_DOUBLE_ARRAY:
      for (auto x : v.double_array_value()) n.push_back(x);
      break;
    default:
      break;
  }
  return n;
}
}  // namespace

std::unique_ptr<dds::ParameterServer> serve_parameters(dds::Node& node, const std::string& component,
                                                       const std::string& config_file,
                                                       const std::vector<std::string>& overrides,
                                                       ApplyParameter apply) {
  const ParamTable& table = param_table(component);
  // A node configured on the command line (a driver) has no file: its values are the overrides.
  const Params values = Params::load(
      table, config_file.empty() ? io::YamlDoc("", YAML::Node(YAML::NodeType::Map)) : io::YamlDoc::load(config_file),
      overrides);
  auto check_and_apply = [&table, apply](const std::vector<rcl_interfaces::msg::Parameter>& ps) -> std::string {
    for (const auto& p : ps) {
      const ParamSpec* spec = table.find(p.name());
      const std::string why = spec ? check_param_value(*spec, to_yaml(p.value())) : "not declared";
      if (!why.empty()) {
        return "parameter '" + p.name() + "' = " + dds::parameter_value_text(p.value()) + " refused: " + why +
               (spec && !spec->unit.empty() ? " (" + spec->unit + ")" : "");
      }
    }
    if (!apply) return "no parameter of " + table.component + " changes at run time";
    for (const auto& p : ps) apply(p.name(), p.value());
    return "";
  };
  return std::make_unique<dds::ParameterServer>(node, parameter_decls(table, values), check_and_apply);
}

}  // namespace bilateral::app
