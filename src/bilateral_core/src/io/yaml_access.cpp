#include "bilateral_io/yaml_access.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace bilateral::io {

YamlDoc YamlDoc::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    YAML::Node n = YAML::Load(ss.str());
    if (!n.IsMap()) throw ConfigError(path, "", "expected a YAML mapping at the top level");
    return YamlDoc(path, n);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("not valid YAML: ") + e.what());
  }
}

YAML::Node YamlDoc::at(const std::string& key) const {
  // Walk by rebinding the handle (reset), never by assignment (which would write the child
  // into the root) and without cloning the document: a scenario with 100000 obstacles is read
  // in one pass, not once per key.
  YAML::Node n;
  n.reset(root_);
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& cn = n;  // const lookup: creates nothing
    const YAML::Node child = cn[part];
    if (!child) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(child);
  }
  return n;
}

void YamlDoc::fail(const std::string& key, const std::string& reason) const { throw ConfigError(file_, key, reason); }

double YamlDoc::get_double(const std::string& key, double fallback) const {
  const YAML::Node n = at(key);
  if (!n) return fallback;
  if (!n.IsScalar()) fail(key, "expected a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(key, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
}

double YamlDoc::require_double(const std::string& key) const {
  if (!at(key)) fail(key, "missing (required)");
  return get_double(key, 0.0);
}

int YamlDoc::get_int(const std::string& key, int fallback) const {
  const YAML::Node n = at(key);
  if (!n) return fallback;
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
  }
}

bool YamlDoc::get_bool(const std::string& key, bool fallback) const {
  const YAML::Node n = at(key);
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

std::string YamlDoc::get_string(const std::string& key, const std::string& fallback) const {
  const YAML::Node n = at(key);
  if (!n) return fallback;
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

core::Vec2 YamlDoc::vec2(const YAML::Node& n, const std::string& key) const {
  if (!n || !n.IsSequence() || n.size() != 2) fail(key, "expected a point [x, y] (two numbers)");
  try {
    const core::Vec2 v(n[0].as<double>(), n[1].as<double>());
    if (!v.allFinite()) fail(key, "coordinates must be finite");
    return v;
  } catch (const YAML::Exception&) {
    fail(key, "expected numeric coordinates [x, y]");
  }
}

core::Vec2 YamlDoc::require_vec2(const std::string& key) const {
  const YAML::Node n = at(key);
  if (!n) fail(key, "missing (required)");
  return vec2(n, key);
}

void YamlDoc::reject_unknown(const std::string& section, const std::vector<std::string>& known) const {
  const YAML::Node n = section.empty() ? root_ : at(section);
  if (!n || !n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const auto& s : known) ok = ok || s == k;
    if (!ok) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      fail(section.empty() ? k : section + "." + k, "unknown key (known: " + list + ")");
    }
  }
}

}  // namespace bilateral::io
