// The faults a driver finds in its device's stream, counted per kind, and when to tell the
// operator (on /uav/warning). A fault kind is in an episode from its first occurrence until it is
// cleared (the device answers again, the body is back). The first occurrence of every episode is
// announced at once, always; repeats within one episode at most once per interval, so a stream
// of bad datagrams cannot flood the warning topic. A new episode after a clearance is announced
// even within the interval (a consumer never sees lost -> back -> back). Time is injected.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace bilateral::protocols {

/// Values equal bilateral_msgs Warning_Constants REASON_* (checked where both are visible).
enum class DeviceFault : uint8_t {
  NoAnswer = 1,             // nothing answers the connection request
  NoData = 2,               // connected or listening, but no data arrives
  ItemAbsent = 3,           // data without the configured body, segment or character
  WrongUpAxis = 4,          // the stream's up axis is not the configured one
  MalformedData = 5,        // datagrams dropped as malformed
  DeviceEmergency = 6,      // the device reports an emergency
  UnsupportedVersion = 7,   // a protocol version the driver cannot parse
  LateReplies = 8,          // replies after their request's window
  ImplausibleValue = 9,     // values no real device sends (a hand tens of metres away): not published
  CommandUnconfirmed = 10,  // a command the device never confirmed by its deadline (emergency, reset, take-off)
  FailsafeAction = 11,      // the driver acted on its own for safety (a landing after navdata loss)
};
inline constexpr int kDeviceFaultKinds = 11;
const char* device_fault_name(DeviceFault f);  // "malformed_data", ...

class DeviceFaultLog {
 public:
  explicit DeviceFaultLog(double report_interval_s = 5.0) : interval_(report_interval_s) {}
  /// Counts n occurrences at time t; true when this is the moment to warn (the first of an
  /// episode, or a repeat an interval after the last report).
  bool occurred(DeviceFault f, double t, uint64_t n = 1);
  /// The episode of f ended; true when one was open (so its end is worth announcing).
  bool cleared(DeviceFault f);
  bool active(DeviceFault f) const { return active_[index(f)]; }
  uint64_t count(DeviceFault f) const { return counts_[index(f)]; }
  uint64_t episodes(DeviceFault f) const { return episodes_[index(f)]; }
  /// {"no_answer":0,...,"late_replies":0}: every kind, for the exit statistics.
  std::string json() const;

 private:
  static std::size_t index(DeviceFault f) { return static_cast<std::size_t>(f) - 1; }
  double interval_;
  std::array<uint64_t, kDeviceFaultKinds> counts_{};
  std::array<uint64_t, kDeviceFaultKinds> episodes_{};
  std::array<double, kDeviceFaultKinds> last_report_{};
  std::array<bool, kDeviceFaultKinds> active_{};
};

}  // namespace bilateral::protocols
