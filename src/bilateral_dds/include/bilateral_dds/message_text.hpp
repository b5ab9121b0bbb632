// Messages as text, through the generated reflection: JSON (one line, exact doubles) and a
// YAML/JSON reader that names the offending field on any mismatch. Used by bilateral_topic,
// the tests and the recorder's tools.
#pragma once
#include <array>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {

/// Thrown by from_yaml: what() is "field.path: reason".
class MessageFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
template <class>
struct IsVector : std::false_type {};
template <class U, class A>
struct IsVector<std::vector<U, A>> : std::true_type {};
template <class>
struct IsArray : std::false_type {};
template <class U, std::size_t N>
struct IsArray<std::array<U, N>> : std::true_type {};

inline void json_string(std::ostream& os, const std::string& s) {
  os << '"';
  for (char c : s) {
    switch (c) {
      case '"':
        os << "\\\"";
        break;
      case '\\':
        os << "\\\\";
        break;
      case '\n':
        os << "\\n";
        break;
      case '\t':
        os << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          os << buf;
        } else {
          os << c;
        }
    }
  }
  os << '"';
}

template <class V>
void to_json(std::ostream& os, const V& v) {
  using bilateral_msgs_reflection::IsMessage;
  using bilateral_msgs_reflection::Reflect;
  if constexpr (std::is_same_v<V, bool>) {
    os << (v ? "true" : "false");
  } else if constexpr (std::is_floating_point_v<V>) {
    if (std::isfinite(v)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
      os << buf;
    } else {
      os << "null";
    }
  } else if constexpr (std::is_integral_v<V>) {
    os << +v;
  } else if constexpr (std::is_same_v<V, std::string>) {
    json_string(os, v);
  } else if constexpr (IsMessage<V>::value) {
    os << '{';
    bool first = true;
    Reflect<V>::for_each_field(v, [&](const char* name, const auto& f) {
      if (!first) os << ',';
      first = false;
      json_string(os, name);
      os << ':';
      to_json(os, f);
    });
    os << '}';
  } else {
    os << '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) os << ',';
      to_json(os, v[i]);
    }
    os << ']';
  }
}

template <class V>
void from_yaml(const YAML::Node& n, V& v, const std::string& path) {
  using bilateral_msgs_reflection::IsMessage;
  using bilateral_msgs_reflection::Reflect;
  auto fail = [&](const std::string& why) {
    throw MessageFormatError((path.empty() ? std::string("<message>") : path) + ": " + why);
  };
  if constexpr (IsMessage<V>::value) {
    if (!n.IsMap()) fail("expected a mapping of fields");
    std::vector<std::string> known;
    Reflect<V>::for_each_field(v, [&](const char* name, auto& f) {
      known.emplace_back(name);
      const YAML::Node child = n[name];
      if (child) from_yaml(child, f, path.empty() ? name : path + "." + name);
    });
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const auto& k : known) ok = ok || k == key;
      if (!ok) fail("unknown field '" + key + "' for " + Reflect<V>::ros_name);
    }
  } else if constexpr (IsVector<V>::value || IsArray<V>::value) {
    if (!n.IsSequence()) fail("expected a sequence");
    if constexpr (IsArray<V>::value) {
      if (n.size() != v.size()) {
        fail("expected exactly " + std::to_string(v.size()) + " elements, got " + std::to_string(n.size()));
      }
    } else {
      v.resize(n.size());
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      if constexpr (std::is_same_v<V, std::vector<bool>>) {  // its elements are proxies, not bools
        bool b = false;
        from_yaml(n[i], b, path + "[" + std::to_string(i) + "]");
        v[i] = b;
      } else {
        from_yaml(n[i], v[i], path + "[" + std::to_string(i) + "]");
      }
    }
  } else {
    if (!n.IsScalar()) fail("expected a scalar value");
    const std::string s = n.Scalar();
    if constexpr (std::is_same_v<V, std::string>) {
      v = s;
    } else if constexpr (std::is_same_v<V, bool>) {
      if (s == "true" || s == "True")
        v = true;
      else if (s == "false" || s == "False")
        v = false;
      else
        fail("expected true or false, got '" + s + "'");
    } else if constexpr (std::is_floating_point_v<V>) {
      char* end = nullptr;
      const double d = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') fail("expected a number, got '" + s + "'");
      v = static_cast<V>(d);
    } else {
      char* end = nullptr;
      errno = 0;
      const long long d = std::strtoll(s.c_str(), &end, 10);
      if (end == s.c_str() || *end != '\0' || errno != 0) fail("expected an integer, got '" + s + "'");
      if (d < static_cast<long long>(std::numeric_limits<V>::min()) ||
          (d > 0 &&
           static_cast<unsigned long long>(d) > static_cast<unsigned long long>(std::numeric_limits<V>::max()))) {
        fail("value " + s + " is out of range for this field");
      }
      v = static_cast<V>(d);
    }
  }
}
}  // namespace detail

template <class T>
std::string to_json(const T& msg) {
  std::ostringstream os;
  detail::to_json(os, msg);
  return os.str();
}

/// Fills msg from YAML or JSON text (JSON is YAML). Fields not given keep their value.
template <class T>
void from_yaml_text(const std::string& text, T& msg) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw MessageFormatError(std::string("not valid YAML/JSON: ") + e.what());
  }
  detail::from_yaml(n, msg, "");
}

/// The full ros2msg schema of T: its .msg text, then each dependency after a line of 80 '='
/// and "MSG: pkg/Name" (the form rosbag2 and Foxglove expect, docs/platform_notes.md).
std::string ros2msg_schema(const std::string& ros_name);
template <class T>
std::string ros2msg_schema() {
  return ros2msg_schema(bilateral_msgs_reflection::Reflect<T>::ros_name);
}

}  // namespace bilateral::dds
