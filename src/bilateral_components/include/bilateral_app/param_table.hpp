// Declarative parameters: one table per component (key, kind, default, range, unit,
// description) drives the parsing of its parameter file, the rejection of unknown keys, the
// `--param component.key=value` overrides every component and launch script takes (as ROS 2's
// `-p`), the parameter list of `--help` and the tables in docs/components.md
// (`bilateral_params --markdown`). A value outside its range, of the wrong kind or under an
// unknown key is a ConfigError naming the file (or --param), the key and the reason, before
// anything starts.
#pragma once
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_dds/parameter_set.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bilateral::app {

enum class ParamKind { Real, Integer, Boolean, Text, Vec2, IntList };

struct ParamSpec {
  std::string key;  // dotted: "r_max", "model.drag", "reaction_time.attentive"
  ParamKind kind;
  std::string default_value;                              // as YAML: "0.6", "true", "[0.0, 0.0]", "aware"
  double min = -std::numeric_limits<double>::infinity();  // numbers (and each list element)
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // (min, max] instead of [min, max]
  std::string unit;            // "m", "s", "Hz", "1/s", "" ...
  std::string description;
  std::vector<std::string> choices;  // Text: the allowed values ("" = any)
  // May change while the component runs (through its parameter services: ros2 param set,
  // bilateral_topic param set), with its effect at once; the others are read-only there.
  bool dynamic = false;
};

struct ParamTable {
  std::string component;
  std::vector<ParamSpec> params;
  const ParamSpec* find(const std::string& key) const;
};

/// The entry of a parameter the core (or a driver node) declares: its key (after prefix), default,
/// range, unit and meaning are the declaration's.
ParamSpec spec_from(const core::ParamDecl& d, const std::string& prefix = "");
ParamSpec spec_from(const core::FlagDecl& d);
ParamSpec spec_from(const core::TextDecl& d);

/// The table of a component ("setpoint_selector", ...) or of a registered node (a driver's);
/// std::out_of_range if there is none.
const ParamTable& param_table(const std::string& component);
/// Makes a table declared outside this package (a driver node's, from its declarations) known to
/// param_table() and --param; the same component registered twice keeps the first.
void register_param_table(ParamTable table);
/// Every component with a table, in the order of docs/components.md.
const std::vector<std::string>& param_components();

/// A component's parameters resolved: the file's value where it has one, else the default;
/// then the --param overrides for this component; every value checked against its spec.
class Params {
 public:
  /// overrides: "component.key=value" (others' components are ignored: the launch scripts pass
  /// one list to every component; a key unknown to this component's table is an error).
  static Params load(const ParamTable& table, const io::YamlDoc& file, const std::vector<std::string>& overrides = {});
  double real(const std::string& key) const;
  int integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  core::Vec2 vec2(const std::string& key) const;
  std::vector<int> int_list(const std::string& key) const;
  /// Where the value of key came from, for error messages: the file, or --param.
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  const std::string& file() const { return file_; }

 private:
  const YAML::Node& value(const std::string& key) const;
  std::string file_;
  std::map<std::string, YAML::Node> values_;
  std::map<std::string, std::string> origin_;  // key -> file or "--param"
};

/// The resolved parameters of a component as ROS 2 parameter declarations: name, type
/// (Real double, Integer integer, Boolean bool, Text string, Vec2 double array, IntList integer
/// array), the description with its unit and choices, its range, read-only unless dynamic.
std::vector<dds::ParameterDecl> parameter_decls(const ParamTable& table, const Params& values);

/// --help's parameter list of a component: key, default, range, unit, description.
std::string params_help(const ParamTable& table);
/// A number's range, "(0, 10]" ("" when unbounded or not a number), as every message, help text
/// and table writes it.
std::string range_text(const ParamSpec& spec);
/// The values a parameter may take: its choices ("z, y"), else its range_text.
std::string allowed_text(const ParamSpec& spec);
/// The markdown table docs/components.md carries for a component.
std::string params_markdown(const ParamTable& table);
/// The one range and kind check of a value against its spec: "" when it is fine, else why not
/// ("must be in (0, 10], got 50"). Files, --param and the parameter services all use it.
std::string check_param_value(const ParamSpec& spec, const YAML::Node& value);

/// Checks "component.key=value" syntax; the component must have a table with that key.
void check_override(const std::string& override_text);

}  // namespace bilateral::app
