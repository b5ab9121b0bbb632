// myo_driver's behaviour without DDS, sockets or a clock: one poll cycle of the thesis's Myo
// streamer (appendix D) at a time. The protocol has no request IDs, but the streamer answers each
// request once: of the replies that follow this cycle's request the newest valid one is
// published; a reply waiting before the next request answers a request whose window passed
// without a reply (a streamer slower than the window, 60-80 ms at 10 Hz) and is published one
// period late (counted "late", reported as LateReplies) unless this cycle's own reply supersedes
// it; one waiting while no request is unanswered is a stray (duplicate, or another client's):
// counted, reported, discarded. Datagrams from other senders are counted ("other_senders") and
// reported as malformed data. Malformed replies are counted and
// reported; a streamer without a valid reply for the timeout is lost (NoData), cleared when it
// answers again. /operator/gesture gets an event on every pose change, before the state that
// carries the new pose, so no handler of the state misses the event.
// The shell (apps/myo_driver.cpp) owns the socket and calls, per cycle:
//   on_waiting_reply(...) for each datagram waiting before the request (on_foreign_datagram for
//   one from another sender) -> send the request -> on_reply(...) for each reply -> end_cycle(t).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"  // FaultOutputs and how the binders attach them
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"
#include "bilateral_protocols/device_faults.hpp"
#include "bilateral_protocols/myo_streamer.hpp"

namespace bilateral::drivers {

// myo_driver's parameters (its options and read-only parameters; core/param_decl.hpp).
namespace myo_decl {
inline constexpr core::TextDecl host{"host", "127.0.0.1", "", "streamer address (the Windows PC)"};
inline constexpr core::ParamDecl port =
    core::integer_param("port", protocols::kMyoDefaultPort, 1, 65535, "streamer UDP port");
inline constexpr core::ParamDecl rate = core::positive_param("rate", 10, 100, "Hz", "poll rate");
inline constexpr core::ParamDecl timeout = core::positive_param("timeout", 1, 60, "s", "silence before DEVICE_LOST");
}  // namespace myo_decl

class MyoPollerNode {
 public:
  static constexpr const char* kName = "myo_driver";
  /// Its DDS ports, the only place they are written (bilateral_nodes/ports.hpp); the shell
  /// keeps the device's sockets or serial port.
  template <class B>
  static void declare_ports(B& b) {
    b.output(nodes::topics::kMyo, &Outputs::myo);
    b.output(nodes::topics::kGesture, &Outputs::gesture);
    b.faults(nodes::topics::kWarning, &Outputs::faults);
  }
  struct Config {
    double rate_hz = myo_decl::rate.default_value;
    double timeout_s = myo_decl::timeout.default_value;
  };
  struct Outputs {
    nodes::Output<bilateral_msgs::msg::MyoState> myo;
    nodes::Output<bilateral_msgs::msg::Gesture> gesture;
    FaultOutputs faults;
  };
  struct Counters {
    uint64_t replies = 0;        // cycles that published a valid reply
    uint64_t malformed = 0;      // replies dropped as malformed
    uint64_t timeouts = 0;       // requests without any reply in their window
    uint64_t late = 0;           // replies after their window, answering an unanswered request (published late)
    uint64_t superseded = 0;     // valid replies replaced by a newer one of the same cycle
    uint64_t stray = 0;          // replies waiting while no request was unanswered (discarded)
    uint64_t other_senders = 0;  // datagrams from another address than the streamer (dropped)
  };

  /// Throws std::invalid_argument for a rate outside (0, 100] or a timeout <= 0. `where` names the
  /// streamer in warnings ("host:port"). The streamer counts as lost timeout_s after t0 if it
  /// never answers.
  MyoPollerNode(const Config& cfg, Outputs out, nodes::Stamper stamp, std::string where, double t0);

  /// How long to wait for this cycle's reply, ms (half the poll period).
  int window_ms() const;
  /// The poll period, s.
  double period() const { return 1.0 / cfg_.rate_hz; }

  /// A datagram from the streamer found waiting before this cycle's request.
  void on_waiting_reply(const uint8_t* data, std::size_t size, double t);
  /// A datagram from another sender than the streamer (dropped, counted, reported).
  void on_foreign_datagram(double t);
  /// A datagram from the streamer after this cycle's request.
  void on_reply(const uint8_t* data, std::size_t size, double t);
  /// The window passed without any reply.
  void on_window_timeout();
  /// Ends the cycle: publishes the newest valid reply, then checks for a silent streamer.
  void end_cycle(double t);

  const Counters& counters() const { return n_; }
  /// {"replies":..,"malformed":..,"timeouts":..,"late":..,"superseded":..,"stray":..,"other_senders":..}
  std::string stats_json() const;

 private:
  void publish(const protocols::MyoSample& s, double t);
  std::optional<protocols::MyoSample> parse(const uint8_t* data, std::size_t size, double t);

  const Config cfg_;
  Outputs out_;
  nodes::Stamper stamp_;
  std::string where_;
  core::StreamWatchdog watch_;
  Counters n_;
  std::optional<protocols::MyoSample> newest_;  // of this cycle
  std::optional<protocols::MyoSample> late_;    // waiting before this cycle's request, answering an earlier one
  int unanswered_ = 0;                          // requests whose window passed without a reply
  uint8_t last_pose_ = 0;
  bool have_pose_ = false;
  uint32_t events_ = 0;
};

}  // namespace bilateral::drivers
