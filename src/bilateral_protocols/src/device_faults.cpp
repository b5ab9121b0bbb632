#include "bilateral_protocols/device_faults.hpp"

namespace bilateral::protocols {

const char* device_fault_name(DeviceFault f) {
  switch (f) {
    case DeviceFault::NoAnswer:
      return "no_answer";
    case DeviceFault::NoData:
      return "no_data";
    case DeviceFault::ItemAbsent:
      return "item_absent";
    case DeviceFault::WrongUpAxis:
      return "wrong_up_axis";
    case DeviceFault::MalformedData:
      return "malformed_data";
    case DeviceFault::DeviceEmergency:
      return "device_emergency";
    case DeviceFault::UnsupportedVersion:
      return "unsupported_version";
    case DeviceFault::LateReplies:
      return "late_replies";
    case DeviceFault::ImplausibleValue:
      return "implausible_value";
    case DeviceFault::CommandUnconfirmed:
      return "command_unconfirmed";
    case DeviceFault::FailsafeAction:
      return "failsafe_action";
  }
  return "unknown";
}

bool DeviceFaultLog::occurred(DeviceFault f, double t, uint64_t n) {
  const std::size_t i = index(f);
  counts_[i] += n;
  if (!active_[i]) {  // a new episode: always announced
    active_[i] = true;
    ++episodes_[i];
  } else if (t - last_report_[i] < interval_) {
    return false;  // a repeat within the episode's interval: counted only
  }
  last_report_[i] = t;
  return true;
}

bool DeviceFaultLog::cleared(DeviceFault f) {
  const std::size_t i = index(f);
  const bool was = active_[i];
  active_[i] = false;
  return was;
}

std::string DeviceFaultLog::json() const {
  std::string out = "{";
  for (int k = 1; k <= kDeviceFaultKinds; ++k) {
    const auto f = static_cast<DeviceFault>(k);
    out += std::string(k > 1 ? "," : "") + "\"" + device_fault_name(f) + "\":" + std::to_string(count(f));
  }
  return out + "}";
}

}  // namespace bilateral::protocols
