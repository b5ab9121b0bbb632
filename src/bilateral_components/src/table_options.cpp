#include "bilateral_app/table_options.hpp"

#include <cctype>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace bilateral::app {
namespace {
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
// The placeholder of --help: the choices of a word, else a name from the unit or the key.
std::string metavar(const ParamSpec& s) {
  if (s.kind == ParamKind::Text) {
    if (!s.choices.empty()) {
      std::string v;
      for (const auto& c : s.choices) v += (v.empty() ? "" : "|") + c;
      return v;
    }
    return upper(s.key.substr(s.key.rfind('_') == std::string::npos ? 0 : s.key.rfind('_') + 1));
  }
  if (s.unit == "s") return "SECONDS";
  if (!s.unit.empty() && s.unit.find('/') == std::string::npos && s.unit.find('^') == std::string::npos)
    return upper(s.unit);
  if (s.kind == ParamKind::Integer)
    return upper(s.key.substr(s.key.rfind('_') == std::string::npos ? 0 : s.key.rfind('_') + 1));
  return "VALUE";
}
std::string help_of(const ParamSpec& s) {
  std::ostringstream os;
  os << s.description << " (default " << (s.default_value == "''" ? "none" : s.default_value);
  if (!range_text(s).empty()) os << "; " << range_text(s);
  if (!s.unit.empty()) os << ' ' << s.unit;
  os << ')';
  return os.str();
}
// A word as a YAML double-quoted scalar, so that an address or a path stays the text it is.
std::string yaml_quoted(const std::string& v) {
  std::string q = "\"";
  for (char c : v) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}
}  // namespace

std::string TableOptions::option_name(const std::string& key) {
  std::string n = "--" + key;
  for (char& c : n)
    if (c == '_') c = '-';
  return n;
}

TableOptions::TableOptions(dds::ArgParser& parser, const ParamTable& table) : table_(table) {
  for (const auto& spec : table.params) {
    if (spec.kind == ParamKind::Boolean) {
      flags_.push_back(false);
      flag_keys_.push_back(spec.key);
      parser.flag(option_name(spec.key), help_of(spec), &flags_.back());
      continue;
    }
    parser.option(option_name(spec.key), metavar(spec), help_of(spec), [this, &spec](const std::string& v) {
      // A word is taken as written (an address, a path), never as YAML.
      YAML::Node n = spec.kind == ParamKind::Text ? YAML::Node(v) : YAML::Load(v);
      std::string why;
      try {
        why = check_param_value(spec, n);
      } catch (const YAML::Exception&) {
        why = "not a value";
      }
      if (why.empty()) given_.push_back(spec.key + "=" + (spec.kind == ParamKind::Text ? yaml_quoted(v) : v));
      return why;
    });
  }
}

std::vector<std::string> TableOptions::overrides() const {
  std::vector<std::string> o;
  for (const auto& g : given_) o.push_back(table_.component + "." + g);
  for (std::size_t k = 0; k < flag_keys_.size(); ++k)
    if (flags_[k]) o.push_back(table_.component + "." + flag_keys_[k] + "=true");
  return o;
}

Params TableOptions::values() const {
  return Params::load(table_, io::YamlDoc("", YAML::Node(YAML::NodeType::Map)), overrides());
}

}  // namespace bilateral::app
