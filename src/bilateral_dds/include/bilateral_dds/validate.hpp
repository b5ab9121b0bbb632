// Generic sample validation through the generated field reflection: a sample carrying NaN or
// infinity anywhere is rejected by every subscriber (and reported), never passed to a core.
#pragma once
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {
namespace detail {
template <class V>
bool non_finite(const V& v, std::string& path);

template <class V>
bool non_finite_elems(const V& seq, std::string& path) {
  for (std::size_t i = 0; i < seq.size(); ++i) {
    if (non_finite(seq[i], path)) {
      path = "[" + std::to_string(i) + "]" + (path.empty() || path[0] == '[' ? path : "." + path);
      return true;
    }
  }
  return false;
}

template <class V>
bool non_finite(const V& v, std::string& path) {
  using bilateral_msgs_reflection::IsMessage;
  using bilateral_msgs_reflection::Reflect;
  if constexpr (std::is_floating_point_v<V>) {
    return !std::isfinite(v);
  } else if constexpr (IsMessage<V>::value) {
    bool bad = false;
    Reflect<V>::for_each_field(v, [&](const char* name, const auto& f) {
      if (bad) return;
      std::string sub;
      if (non_finite(f, sub)) {
        bad = true;
        path = sub.empty() ? name : (sub[0] == '[' ? name + sub : std::string(name) + "." + sub);
      }
    });
    return bad;
  } else if constexpr (std::is_same_v<V, std::string> || std::is_arithmetic_v<V>) {
    return false;
  } else {
    return non_finite_elems(v, path);
  }
}
}  // namespace detail

/// Returns "" when every floating-point field is finite, else the path of the first bad field
/// (e.g. "pose.pose.position.x").
template <class T>
std::string find_non_finite(const T& sample) {
  std::string path;
  return detail::non_finite(sample, path) ? (path.empty() ? std::string("<value>") : path) : "";
}

}  // namespace bilateral::dds
