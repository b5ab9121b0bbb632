// What every node class shares. A node is one component's behaviour without DDS, files or a
// clock: typed inputs on_*(message, t), tick(t) for what happens on its own schedule, outputs
// through Output callbacks, time injected as seconds on a monotonic clock. The component
// executables bind the inputs to DDS subscribers and the outputs to publishers (thin shells);
// the lockstep runner binds both to an in-memory bus in simulated time; unit tests call them.
#pragma once
#include <functional>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::nodes {

template <class T>
using Output = std::function<void(const T&)>;

/// The header stamp of a message made at time t (the live shells stamp wall-clock time, the
/// lockstep runner simulated time).
using Stamper = std::function<builtin_interfaces::msg::Time(double t)>;

/// t seconds as a stamp (simulated time).
inline builtin_interfaces::msg::Time stamp_from_seconds(double t) {
  builtin_interfaces::msg::Time s;
  const double whole = static_cast<double>(static_cast<int64_t>(t));
  s.sec(static_cast<int32_t>(whole));
  s.nanosec(static_cast<uint32_t>((t - whole) * 1e9));
  return s;
}

}  // namespace bilateral::nodes
