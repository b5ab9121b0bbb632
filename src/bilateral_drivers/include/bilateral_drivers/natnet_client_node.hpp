// optitrack_driver's behaviour without DDS, sockets or a clock: a NatNet client of OptiTrack
// Motive. It asks for the stream (NAT_CONNECT, again every second while no frames arrive and
// after a loss), learns the stream version from the server info (again after every reconnect),
// keeps the unicast subscription alive (NAT_KEEPALIVE every second), reads frames from either
// socket (servers that answer the CONNECT's address send them to the command socket), and
// turns the configured rigid body into the UAV's state: full orientation, Y-up streams turned
// Z-up, velocity and yaw rate from the frames' own timestamps (low-pass filtered, started afresh
// after a tracking loss, a restart or another server: no old velocity carries over). Faults: no
// server, server silent, body absent, wrong up axis (its states withheld while it lasts: a state
// in the wrong frame would steer the UAV wrongly), malformed packets, unsupported version. The shell
// (apps/optitrack_driver.cpp) owns the sockets: tick() every few ms, on_packet() for each datagram, command() sent to
// the server.
#pragma once
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"  // FaultOutputs and how the binders attach them
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"
#include "bilateral_protocols/device_faults.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/sequence_filter.hpp"

namespace bilateral::drivers {

// optitrack_driver's parameters (its options and read-only parameters; core/param_decl.hpp).
namespace natnet_decl {
inline constexpr core::TextDecl server{"server", "127.0.0.1", "", "the Motive PC"};
inline constexpr core::ParamDecl command_port =
    core::integer_param("command_port", protocols::kNatNetCommandPort, 1, 65535, "Motive's command port");
inline constexpr core::ParamDecl data_port =
    core::integer_param("data_port", protocols::kNatNetDataPort, 1, 65535, "local port Motive streams to");
inline constexpr core::TextDecl bind{"bind", "0.0.0.0", "", "local address for the data port"};
inline constexpr core::ParamDecl rigid_body =
    core::integer_param("rigid_body", 1, 0, 2147483647, "streaming ID of the UAV's rigid body");
inline constexpr core::TextDecl up_axis{"up_axis", "z", "z|y",
                                        "Motive's streaming up axis (Motive's own default is y: Y-up is turned into "
                                        "the map's Z-up by (x, y, z) -> (x, -z, y))"};
inline constexpr core::ParamDecl timeout =
    core::positive_param("timeout", 1, 60, "s", "silence before DEVICE_LOST and reconnecting");
inline constexpr core::TextDecl multicast{"multicast", "", "",
                                          "receive frames from this multicast group on data_port, joined on the bind "
                                          "interface (Motive's multicast mode, group 239.255.42.99); none: unicast"};
inline constexpr core::ParamDecl velocity_filter =
    core::positive_param("velocity_filter", 0.3, 1, "", "low-pass factor of the velocity estimate");
}  // namespace natnet_decl

class NatNetClientNode {
 public:
  static constexpr const char* kName = "optitrack_driver";
  /// Its DDS ports, the only place they are written (bilateral_nodes/ports.hpp); the shell
  /// keeps the device's sockets or serial port.
  template <class B>
  static void declare_ports(B& b) {
    b.output(nodes::topics::kState, &Outputs::state);
    b.faults(nodes::topics::kWarning, &Outputs::faults);
  }
  struct Config {
    int32_t rigid_body = static_cast<int32_t>(natnet_decl::rigid_body.default_value);
    bool y_up = false;  // natnet_decl::up_axis "y": (x, y, z) -> (x, -z, y)
    double velocity_alpha = natnet_decl::velocity_filter.default_value;
    double timeout_s = natnet_decl::timeout.default_value;
    std::string where;  // the server, "host:port", named in warnings
  };
  struct Outputs {
    nodes::Output<nav_msgs::msg::Odometry> state;
    /// A packet for the server's command port (connect, keep-alive).
    nodes::Output<std::vector<uint8_t>> command;
    FaultOutputs faults;
  };
  struct Counters {
    uint64_t frames = 0;             // frames parsed and in order
    uint64_t published = 0;          // states published
    uint64_t gaps = 0;               // frame numbers skipped
    uint64_t untracked = 0;          // frames with the body present but not tracked
    uint64_t before_version = 0;     // frames dropped before the server info told the layout
    uint64_t on_command_socket = 0;  // frames that came on the command socket
    uint64_t withheld = 0;           // states not published: the body's up axis is wrong
  };

  /// Throws std::invalid_argument for alpha outside (0, 1] or timeout <= 0.
  NatNetClientNode(const Config& cfg, Outputs out, nodes::Stamper stamp, double t0);

  /// Connection upkeep and the stream checks; call at least every 10 ms.
  void tick(double t);
  /// A datagram from the server, on the command socket or the data port.
  void on_packet(const uint8_t* data, std::size_t size, double t, bool command_socket);

  const Counters& counters() const { return n_; }
  /// "major.minor" of the server's stream, "" before its server info.
  std::string version() const;
  /// The counters plus out-of-order frames and the version.
  std::string stats_json() const;

 private:
  void on_server_info(const uint8_t* data, std::size_t size, double t);
  void on_frame(const uint8_t* data, std::size_t size, double t);
  void on_body(const protocols::NatNetRigidBody& b, double timestamp_s, double t);

  const Config cfg_;
  Outputs out_;
  nodes::Stamper stamp_;
  const double start_;
  protocols::NatNetVersion version_;
  bool have_version_ = false;
  std::string unsupported_;           // why the server's version cannot be parsed ("" = it can)
  core::StreamWatchdog frame_watch_;  // lost only once frames came
  protocols::SequenceFilter order_;
  double last_body_t_, last_connect_ = -1e9, last_keepalive_, info_t_ = -1;
  bool body_present_ = false;
  double tilted_since_ = -1;
  bool wrong_axis_ = false;  // the up axis has been wrong for over 1 s: states withheld
  int32_t last_frame_ = 0;
  bool have_prev_ = false;
  double prev_ts_ = 0, prev_yaw_ = 0, yaw_rate_ = 0;
  bool vel_started_ = false;  // the filter has had its first difference since the last restart
  Eigen::Vector3d prev_pos_{0, 0, 0}, vel_{0, 0, 0};
  std::set<int32_t> bodies_seen_;
  Counters n_;
};

}  // namespace bilateral::drivers
