// Helpers of the node tests (test_nodes, test_fleet_nodes): an output that keeps what a node
// publishes, and a count of warnings by code.
#pragma once
#include <cstdint>
#include <vector>

#include "bilateral_msgs/reflection.hpp"
#include "bilateral_nodes/node_io.hpp"

namespace bilateral::test {

template <class T>
struct Sink {
  std::vector<T> got;
  nodes::Output<T> out() {
    return [this](const T& m) { got.push_back(m); };
  }
};

inline int count_code(const std::vector<bilateral_msgs::msg::Warning>& ws, uint8_t code, bool active) {
  int n = 0;
  for (const auto& w : ws) n += (w.code() == code && w.active() == active) ? 1 : 0;
  return n;
}

}  // namespace bilateral::test
