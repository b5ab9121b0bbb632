// How a driver's node class reports device faults without knowing where they go: the shells bind
// these to DeviceWarnings (/uav/warning, rate limited, and the exit statistics) through the
// node's declared `faults` port (attach_fault_reports in device_warning.hpp), the unit tests
// to a recorder.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "bilateral_protocols/device_faults.hpp"

namespace bilateral::drivers {

struct FaultOutputs {
  /// A counted fault (n occurrences at t): returns true when it was reported now.
  std::function<bool(protocols::DeviceFault, double t, const std::string& text, uint64_t n)> fault;
  /// A fault condition that ended (the device answers again, the body is back, ...).
  std::function<void(protocols::DeviceFault, const std::string& text)> cleared;
};

}  // namespace bilateral::drivers
