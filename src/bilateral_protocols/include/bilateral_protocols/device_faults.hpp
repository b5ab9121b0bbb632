// The faults a driver finds in its device's stream, counted per kind, and when to tell the
// operator (on /uav/warning): the first occurrence at once, then at most once per interval while
// it goes on, so a stream of bad datagrams cannot flood the warning topic. Time is injected.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace bilateral::protocols {

/// Values equal bilateral_msgs Warning_Constants REASON_* (checked where both are visible).
enum class DeviceFault : uint8_t {
  NoAnswer = 1,            // nothing answers the connection request
  NoData = 2,              // connected or listening, but no data arrives
  ItemAbsent = 3,          // data without the configured body, segment or character
  WrongUpAxis = 4,         // the stream's up axis is not the configured one
  MalformedData = 5,       // datagrams dropped as malformed
  DeviceEmergency = 6,     // the device reports an emergency
  UnsupportedVersion = 7,  // a protocol version the driver cannot parse
  LateReplies = 8,         // replies after their request's window (discarded)
};
inline constexpr int kDeviceFaultKinds = 8;
const char* device_fault_name(DeviceFault f);  // "malformed_data", ...

class DeviceFaultLog {
 public:
  explicit DeviceFaultLog(double report_interval_s = 5.0) : interval_(report_interval_s) {}
  /// Counts n occurrences at time t; true when this is the moment to warn.
  bool occurred(DeviceFault f, double t, uint64_t n = 1);
  uint64_t count(DeviceFault f) const { return counts_[index(f)]; }
  /// {"no_answer":0,...,"late_replies":0}: every kind, for the exit statistics.
  std::string json() const;

 private:
  static std::size_t index(DeviceFault f) { return static_cast<std::size_t>(f) - 1; }
  double interval_;
  std::array<uint64_t, kDeviceFaultKinds> counts_{};
  std::array<double, kDeviceFaultKinds> last_report_{-1e18, -1e18, -1e18, -1e18, -1e18, -1e18, -1e18, -1e18};
};

}  // namespace bilateral::protocols
