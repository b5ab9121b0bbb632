// haptic_driver's behaviour without DDS, a serial port or a clock: the host side of the armband's
// framed serial protocol (firmware/haptic_armband/common/protocol.h). On a newly opened port it
// says HELLO and waits up to 0.5 s for VERSION (another protocol version, or silence, is a lost
// armband; version 1 firmware is still served); then each /operator/haptic cue becomes START
// (pattern, intensity and, for a fleet's cue on version 2 firmware, the UAV: the armband taps its
// number first) or STOP with a sequence number, PING keeps the firmware's 0.5 s watchdog fed every 200 ms, and ACK,
// NACK and DONE replies are counted. A lost armband is one fault report with its reason (NoAnswer: cannot open, or no
// answer to HELLO; UnsupportedVersion: another protocol; NoData: port gone, write failed, or no reply to the PINGs for
// kReplyTimeoutS with the port still open), the port is given up and retried every second; its return clears that
// fault. The shell (apps/haptic_driver.cpp) owns the port and serialises every call with one mutex: every 5 ms,
// wants_open() -> open -> on_opened() / on_open_failed(); on_bytes() with what was read (on_port_gone() when the read
// fails); tick(); close its port when port_open() is false.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "bilateral_core/param_decl.hpp"
#include "bilateral_drivers/device_warning.hpp"  // FaultOutputs and how the binders attach them
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

extern "C" {
#include "pattern_engine.h"  // PE_IDENTITY_MAX
#include "protocol.h"
}

namespace bilateral::drivers {

// haptic_driver's parameters (its options and read-only parameters; core/param_decl.hpp).
namespace armband_decl {
inline constexpr core::TextDecl port{"port", "/dev/ttyACM0", "",
                                     "serial port of the Arduino (a pty of haptic_sim works too)"};
}  // namespace armband_decl

class ArmbandLinkNode {
 public:
  static constexpr const char* kName = "haptic_driver";
  /// Its DDS ports, the only place they are written (bilateral_nodes/ports.hpp); the shell
  /// keeps the device's sockets or serial port.
  template <class B>
  static void declare_ports(B& b) {
    b.faults(nodes::topics::kWarning, &Outputs::faults);
    b.input(nodes::topics::kHaptic, &ArmbandLinkNode::on_cue);
  }
  struct Config {
    std::string port_name;  // named in warnings
  };
  struct Outputs {
    /// Bytes for the armband; false when the write failed.
    std::function<bool(const uint8_t* data, std::size_t n)> write;
    FaultOutputs faults;
  };
  struct Counters {
    uint64_t acks = 0, nacks = 0, dones = 0, garbled = 0;
    uint64_t cues_sent = 0, cues_dropped = 0;  // dropped: more than 16 waiting
    uint64_t cues_unidentified = 0;            // a fleet's cue played without its UAV (version 1, UAV > 8)
  };
  static constexpr double kRetryS = 1.0;         // between attempts to open the port
  static constexpr double kHelloTimeoutS = 0.5;  // HELLO -> VERSION
  static constexpr double kPingPeriodS = 0.2;    // below the firmware's 0.5 s watchdog
  static constexpr double kReplyTimeoutS = 1.0;  // five PINGs without any reply: the firmware is gone
  static constexpr std::size_t kQueueMax = 16;
  static constexpr uint8_t kOldestVersion = 1;  // firmware that cannot tap a UAV's number

  ArmbandLinkNode(const Config& cfg, Outputs out, double t0);

  bool wants_open(double t) const { return !open_ && t >= next_try_; }
  void on_opened(double t);
  void on_open_failed(const std::string& why, double t);
  void on_port_gone(double t);
  void on_bytes(const uint8_t* data, std::size_t n, double t);
  void on_cue(const bilateral_msgs::msg::HapticCue& c);
  /// Handshake timeout, queued cues, keep-alive.
  void tick(double t);
  /// Leaves the armband quiet (STOP) at shutdown, if it is reachable.
  void stop();

  bool port_open() const { return open_; }
  bool connected() const { return connected_; }
  const Counters& counters() const { return n_; }

 private:
  bool send(uint8_t cmd, std::initializer_list<uint8_t> payload);
  void lost(protocols::DeviceFault kind, const std::string& why, double t);
  uint32_t ms(double t) const { return static_cast<uint32_t>((t - t0_) * 1000); }

  const Config cfg_;
  Outputs out_;
  const double t0_;
  proto_parser parser_{};
  bool open_ = false, connected_ = false;
  uint8_t version_ = 0;                              // the connected firmware's protocol version
  std::optional<protocols::DeviceFault> lost_kind_;  // the reported loss, until the armband is back
  double last_reply_ = 0;                            // the last valid frame from the armband
  double next_try_, hello_sent_ = 0, last_ping_ = 0;
  uint8_t seq_ = 0;
  std::deque<bilateral_msgs::msg::HapticCue> queue_;
  Counters n_;
};

}  // namespace bilateral::drivers
