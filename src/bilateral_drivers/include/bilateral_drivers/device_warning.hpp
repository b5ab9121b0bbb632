// Where a driver's device faults reach the operator: warnings with the fault as reason code
// (every episode announced, repeats thinned by the DeviceFaultLog) through the Output its node
// declares as its `faults` port on /uav/warning, and the counts in the exit statistics
// ("device_faults", DdsBinder). /uav/warning is volatile, so a fault found before any reader
// matched (a missing device at start) would reach nobody: the warning of every open episode is
// kept and published again by announce_open() (DdsBinder::announce_faults(), when the number of
// matched readers grew). Without DDS: the binders give it its Output.
#pragma once
#include <map>
#include <string>

#include <memory>

#include "bilateral_app/convert.hpp"
#include "bilateral_drivers/fault_outputs.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_protocols/device_faults.hpp"

namespace bilateral::drivers {

namespace WC = bilateral_msgs::msg::Warning_Constants;
using protocols::DeviceFault;
static_assert(static_cast<uint8_t>(DeviceFault::NoAnswer) == WC::REASON_NO_ANSWER);
static_assert(static_cast<uint8_t>(DeviceFault::NoData) == WC::REASON_NO_DATA);
static_assert(static_cast<uint8_t>(DeviceFault::ItemAbsent) == WC::REASON_ITEM_ABSENT);
static_assert(static_cast<uint8_t>(DeviceFault::WrongUpAxis) == WC::REASON_WRONG_UP_AXIS);
static_assert(static_cast<uint8_t>(DeviceFault::MalformedData) == WC::REASON_MALFORMED_DATA);
static_assert(static_cast<uint8_t>(DeviceFault::DeviceEmergency) == WC::REASON_DEVICE_EMERGENCY);
static_assert(static_cast<uint8_t>(DeviceFault::UnsupportedVersion) == WC::REASON_UNSUPPORTED_VERSION);
static_assert(static_cast<uint8_t>(DeviceFault::LateReplies) == WC::REASON_LATE_REPLIES);
static_assert(static_cast<uint8_t>(DeviceFault::ImplausibleValue) == WC::REASON_IMPLAUSIBLE_VALUE);
static_assert(static_cast<uint8_t>(DeviceFault::CommandUnconfirmed) == WC::REASON_COMMAND_UNCONFIRMED);
static_assert(static_cast<uint8_t>(DeviceFault::FailsafeAction) == WC::REASON_FAILSAFE_ACTION);

class DeviceWarnings {
 public:
  DeviceWarnings(nodes::Output<bilateral_msgs::msg::Warning> publish, std::string source,
                 double report_interval_s = 5.0)
      : publish_(std::move(publish)), source_(std::move(source)), log_(report_interval_s) {}

  /// Counts the fault; publishes DEVICE_FAULT (or DEVICE_LOST for NoAnswer / NoData) with the
  /// reason when the log says it is time. Returns true when it published.
  bool fault(DeviceFault f, double t, const std::string& text, uint64_t n = 1) {
    if (!log_.occurred(f, t, n)) return false;
    const bool lost = f == DeviceFault::NoAnswer || f == DeviceFault::NoData;
    const bool severe = lost || f == DeviceFault::DeviceEmergency || f == DeviceFault::CommandUnconfirmed ||
                        f == DeviceFault::FailsafeAction;
    auto w =
        app::make_warning(lost ? WC::DEVICE_LOST : WC::DEVICE_FAULT, severe ? WC::SEVERITY_ERROR : WC::SEVERITY_WARNING,
                          true, {0, 0}, source_, text + " (" + std::to_string(log_.count(f)) + " so far)");
    w.reason(static_cast<uint8_t>(f));
    open_[f] = w;
    publish_(w);
    return true;
  }
  /// A condition that ended (the device answers again, the body is back): severity info,
  /// inactive; published only when the episode was announced (never "back" without "lost").
  void cleared(DeviceFault f, const std::string& text) {
    if (!log_.cleared(f)) return;
    open_.erase(f);
    const bool lost = f == DeviceFault::NoAnswer || f == DeviceFault::NoData;
    auto w =
        app::make_warning(lost ? WC::DEVICE_LOST : WC::DEVICE_FAULT, WC::SEVERITY_INFO, false, {0, 0}, source_, text);
    w.reason(static_cast<uint8_t>(f));
    publish_(w);
  }
  /// Publishes the warning of every open episode again (for readers that joined after the
  /// fault was found). Returns how many it sent.
  int announce_open() {
    for (const auto& [f, w] : open_) publish_(w);
    return static_cast<int>(open_.size());
  }
  /// fault() and cleared() as a node class's FaultOutputs.
  FaultOutputs outputs() {
    return {[this](DeviceFault f, double t, const std::string& text, uint64_t n) { return fault(f, t, text, n); },
            [this](DeviceFault f, const std::string& text) { cleared(f, text); }};
  }
  const protocols::DeviceFaultLog& log() const { return log_; }
  /// The counts, for the exit statistics.
  std::string json() const { return log_.json(); }

 private:
  nodes::Output<bilateral_msgs::msg::Warning> publish_;
  std::string source_;
  protocols::DeviceFaultLog log_;
  std::map<DeviceFault, bilateral_msgs::msg::Warning> open_;  // the last warning of each open episode
};

/// A node's `faults` port bound (found by the binders through the FaultOutputs type): the
/// reports go out through publish, named after the node; the returned object owns them.
inline std::shared_ptr<DeviceWarnings> attach_fault_reports(nodes::Output<bilateral_msgs::msg::Warning> publish,
                                                            const std::string& source, FaultOutputs& faults) {
  auto w = std::make_shared<DeviceWarnings>(std::move(publish), source);
  faults = w->outputs();
  return w;
}

}  // namespace bilateral::drivers
