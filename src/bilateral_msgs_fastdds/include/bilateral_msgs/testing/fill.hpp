// Deterministic, field-by-field distinct values for any message type (through the generated
// reflection), so a round trip that drops, swaps or truncates a field is caught.
#pragma once
#include <string>
#include <type_traits>
#include <vector>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::test {

template <class V>
void fill(V& v, int& counter) {
  using bilateral_msgs_reflection::IsMessage;
  using bilateral_msgs_reflection::Reflect;
  ++counter;
  if constexpr (std::is_same_v<V, bool>) {
    v = (counter % 2) == 0;
  } else if constexpr (std::is_floating_point_v<V>) {
    v = static_cast<V>(counter * 1.25 + 0.1);  // not exact in binary: exercises full precision
  } else if constexpr (std::is_integral_v<V>) {
    v = static_cast<V>(counter % 100 + (std::is_signed_v<V> ? -50 : 1));
  } else if constexpr (std::is_same_v<V, std::string>) {
    v = "s" + std::to_string(counter) + " \"quoted\" ü";
  } else if constexpr (IsMessage<V>::value) {
    Reflect<V>::for_each_field(v, [&](const char*, auto& f) { fill(f, counter); });
  } else if constexpr (std::is_same_v<V, std::vector<bool>>) {  // elements are proxies, not bools
    v.resize(3);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = (++counter % 2) == 0;
  } else if constexpr (std::is_same_v<V, std::vector<typename V::value_type>>) {
    v.resize(3);
    for (auto& e : v) fill(e, counter);
  } else {
    for (auto& e : v) fill(e, counter);
  }
}

template <class T>
T filled(int seed) {
  T msg{};
  int counter = seed;
  fill(msg, counter);
  return msg;
}

}  // namespace bilateral::test
