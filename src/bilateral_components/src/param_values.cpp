#include <cmath>
#include <sstream>

#include "bilateral_app/param_table.hpp"
#include "bilateral_io/config_error.hpp"

namespace bilateral::app {
namespace {
const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::Real:
      return "a number";
    case ParamKind::Integer:
      return "an integer";
    case ParamKind::Boolean:
      return "true or false";
    case ParamKind::Text:
      return "a word";
    case ParamKind::Vec2:
      return "[x, y]";
    case ParamKind::IntList:
      return "a list of integers";
  }
  return "?";
}
bool is_section(const ParamTable& t, const std::string& prefix) {
  for (const auto& p : t.params)
    if (p.key.rfind(prefix + ".", 0) == 0) return true;
  return false;
}
void reject_unknown(const ParamTable& t, const YAML::Node& n, const std::string& prefix, const std::string& file) {
  if (!n || !n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string key = (prefix.empty() ? "" : prefix + ".") + kv.first.as<std::string>();
    if (t.find(key)) continue;
    if (is_section(t, key)) {
      reject_unknown(t, kv.second, key, file);
      continue;
    }
    std::string known;
    for (const auto& p : t.params) known += (known.empty() ? "" : ", ") + p.key;
    throw io::ConfigError(file, key, "unknown key of " + t.component + " (known: " + known + ")");
  }
}
}  // namespace

// The value checked against its spec; "" when it is fine, else why not.
std::string check_param_value(const ParamSpec& s, const YAML::Node& v) {
  auto in_range = [&](double x) {
    const bool lo_ok = s.min_exclusive ? x > s.min : x >= s.min;
    return std::isfinite(x) && lo_ok && x <= s.max;
  };
  const std::string range = range_text(s);
  try {
    switch (s.kind) {
      case ParamKind::Real:
      case ParamKind::Integer: {
        if (!v.IsScalar()) return std::string("must be ") + kind_name(s.kind);
        const double x = v.as<double>();
        if (s.kind == ParamKind::Integer && x != std::floor(x)) return "must be an integer";
        if (!in_range(x)) return "must be in " + range + ", got " + v.Scalar();
        return "";
      }
      case ParamKind::Boolean:
        if (!v.IsScalar()) return "must be true or false";
        v.as<bool>();
        return "";
      case ParamKind::Text: {
        if (!v.IsScalar()) return "must be a word";
        if (s.choices.empty()) return "";
        std::string list;
        for (const auto& c : s.choices) {
          if (c == v.Scalar()) return "";
          list += (list.empty() ? "" : ", ") + c;
        }
        return "'" + v.Scalar() + "' is not one of " + list;
      }
      case ParamKind::Vec2:
        if (!v.IsSequence() || v.size() != 2) return "must be [x, y]";
        for (const auto& e : v)
          if (!in_range(e.as<double>())) return "coordinates must be in " + range;
        return "";
      case ParamKind::IntList:
        if (!v.IsSequence()) return "must be a list of integers";
        for (const auto& e : v) {
          const double x = e.as<double>();
          if (x != std::floor(x) || !in_range(x)) return "elements must be integers in " + range;
        }
        return "";
    }
  } catch (const YAML::Exception&) {
    return std::string("must be ") + kind_name(s.kind);
  }
  return "";
}
namespace {
std::string check(const ParamSpec& s, const YAML::Node& v) { return check_param_value(s, v); }
}  // namespace

void check_override(const std::string& o) {
  const auto eq = o.find('='), dot = o.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || eq + 1 > o.size())
    throw io::ConfigError("--param", o, "expected component.key=value, e.g. setpoint_selector.r_max=0.5");
  const std::string component = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1);
  const ParamTable* t = nullptr;
  try {
    t = &param_table(component);
  } catch (const std::out_of_range&) {
    std::string list;
    for (const auto& c : param_components()) list += (list.empty() ? "" : ", ") + c;
    throw io::ConfigError("--param", o, "no component '" + component + "' with parameters (" + list + ")");
  }
  if (!t->find(key)) throw io::ConfigError("--param", component + "." + key, "unknown key of " + component);
}

Params Params::load(const ParamTable& table, const io::YamlDoc& file, const std::vector<std::string>& overrides) {
  reject_unknown(table, file.root(), "", file.file());
  Params p;
  p.file_ = file.file();
  for (const auto& s : table.params) {
    const YAML::Node v = file.at(s.key);
    if (v) {
      p.values_[s.key] = YAML::Clone(v);
      p.origin_[s.key] = file.file();
    } else {
      p.values_[s.key] = YAML::Load(s.default_value);
      p.origin_[s.key] = "default";
    }
  }
  for (const auto& o : overrides) {
    check_override(o);
    const auto eq = o.find('='), dot = o.find('.');
    if (o.substr(0, dot) != table.component) continue;
    const std::string key = o.substr(dot + 1, eq - dot - 1);
    try {
      p.values_[key] = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw io::ConfigError("--param", table.component + "." + key, std::string("not a YAML value: ") + e.what());
    }
    p.origin_[key] = "--param";
  }
  for (const auto& s : table.params) {
    const std::string why = check(s, p.values_.at(s.key));
    if (!why.empty()) p.fail(s.key, why);
  }
  return p;
}

void Params::fail(const std::string& key, const std::string& reason) const {
  const auto o = origin_.find(key);
  const std::string where = o == origin_.end() || o->second == "default" ? file_ : o->second;
  throw io::ConfigError(where, key, reason);
}

const YAML::Node& Params::value(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("parameter '" + key + "' is not in the table");
  return it->second;
}
double Params::real(const std::string& key) const { return value(key).as<double>(); }
int Params::integer(const std::string& key) const { return static_cast<int>(value(key).as<double>()); }
bool Params::boolean(const std::string& key) const { return value(key).as<bool>(); }
std::string Params::text(const std::string& key) const { return value(key).Scalar(); }
core::Vec2 Params::vec2(const std::string& key) const {
  const YAML::Node& v = value(key);
  return {v[0].as<double>(), v[1].as<double>()};
}
std::vector<int> Params::int_list(const std::string& key) const {
  std::vector<int> out;
  for (const auto& e : value(key)) out.push_back(static_cast<int>(e.as<double>()));
  return out;
}

std::string params_help(const ParamTable& t) {
  std::ostringstream os;
  os << "Parameters (" << t.component << ".yaml, or --param " << t.component << ".KEY=VALUE):\n";
  for (const auto& s : t.params) {
    os << "  " << s.key << " = " << s.default_value;
    if (!s.unit.empty()) os << " " << s.unit;
    const std::string r = range_text(s);
    if (!r.empty()) os << "  " << r;
    if (!s.choices.empty()) {
      os << "  {";
      for (std::size_t k = 0; k < s.choices.size(); ++k) os << (k ? "|" : "") << s.choices[k];
      os << "}";
    }
    os << "\n      " << s.description << "\n";
  }
  return os.str();
}

std::string range_text(const ParamSpec& s) {
  if (s.kind != ParamKind::Real && s.kind != ParamKind::Integer && s.kind != ParamKind::IntList &&
      s.kind != ParamKind::Vec2)
    return "";
  if (std::isinf(s.min) && std::isinf(s.max)) return "";
  std::ostringstream os;
  os.precision(10);  // a port or an ID in full, not 2.14748e+09
  os << (s.min_exclusive ? "(" : "[") << s.min << ", " << s.max << "]";
  return os.str();
}

std::string allowed_text(const ParamSpec& s) {
  if (s.choices.empty()) return range_text(s);
  std::string r;
  for (std::size_t k = 0; k < s.choices.size(); ++k) r += (k ? ", " : "") + s.choices[k];
  return r;
}

std::string params_markdown(const ParamTable& t) {
  std::ostringstream os;
  os << "| key | default | range | unit | meaning |\n|---|---|---|---|---|\n";
  for (const auto& s : t.params)
    os << "| `" << s.key << "` | " << s.default_value << " | " << allowed_text(s) << " | " << s.unit << " | "
       << s.description << " |\n";
  return os.str();
}

}  // namespace bilateral::app
