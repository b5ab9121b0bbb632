// ardrone_driver's behaviour without DDS, sockets or a clock: the AR.Drone 2.0 link. Every 30 ms
// cycle sends the flight state's AT commands (protocols::ArdroneFlight: REF levels, the emergency
// edge only where it applies, FTRIM, CTRL ack) and one AT*PCMD: the latest /uav/cmd_vel while
// the drone is meant to fly and the command is fresh, else hover (all zero); AT*COMWDG every
// second. Navdata (demo mode, checksum checked, out-of-order dropped) becomes /uav/drone_status
// and drives the flight state. Faults: malformed navdata, the drone's own emergency, silence
// (NoData, with the navdata trigger and the demo-mode CONFIG re-sent every second). Refused
// flight commands are published as UNSAFE_VALUE_REFUSED naming the requester.
// The shell (apps/ardrone_driver.cpp) owns the sockets and serialises every call with one mutex:
//   start(t), then cycle(t), on_navdata(...) for each datagram, check(t) every 30 ms;
//   on_cmd_vel / on_flight_command from the subscribers; land_on_exit() at shutdown.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"  // FaultOutputs and how the binders attach them
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"
#include "bilateral_protocols/ardrone.hpp"
#include "bilateral_protocols/ardrone_flight.hpp"
#include "bilateral_protocols/device_faults.hpp"
#include "bilateral_protocols/sequence_filter.hpp"

namespace bilateral::drivers {

// ardrone_driver's parameters (its options and read-only parameters; core/param_decl.hpp).
namespace ardrone_decl {
inline constexpr core::TextDecl host{"host", "192.168.1.1", "", "the drone's address (its own Wi-Fi)"};
inline constexpr core::ParamDecl at_port =
    core::integer_param("at_port", protocols::kArdroneAtPort, 1, 65535, "AT command port");
inline constexpr core::ParamDecl navdata_port =
    core::integer_param("navdata_port", protocols::kArdroneNavdataPort, 1, 65535, "navdata port");
inline constexpr core::ParamDecl cmd_timeout =
    core::positive_param("cmd_timeout", 0.1, 10, "s", "hover when cmd_vel is older");
inline constexpr core::ParamDecl navdata_timeout =
    core::positive_param("navdata_timeout", 1, 60, "s", "DEVICE_LOST after this long without navdata");
inline constexpr core::FlagDecl takeoff{"takeoff", false,
                                        "take off on start (else: stay landed until a TAKEOFF flight command)"};
}  // namespace ardrone_decl

class ArdroneLinkNode {
 public:
  static constexpr const char* kName = "ardrone_driver";
  /// Its DDS ports, the only place they are written (bilateral_nodes/ports.hpp); the shell
  /// keeps the device's sockets or serial port.
  template <class B>
  static void declare_ports(B& b) {
    b.output(nodes::topics::kDroneStatus, &Outputs::status);
    b.output(nodes::topics::kWarning, &Outputs::warning);
    b.faults(nodes::topics::kWarning, &Outputs::faults);
    b.startup(&ArdroneLinkNode::start);
    b.input(nodes::topics::kCmdVel, &ArdroneLinkNode::on_cmd_vel);
    b.input(nodes::topics::kFlightCommand, &ArdroneLinkNode::on_flight_command);
  }
  struct Config {
    double cmd_timeout_s = ardrone_decl::cmd_timeout.default_value;
    double nav_timeout_s = ardrone_decl::navdata_timeout.default_value;
    bool takeoff = ardrone_decl::takeoff.default_value;
    std::string host;  // the drone, named in warnings
  };
  struct Outputs {
    nodes::Output<bilateral_msgs::msg::DroneStatus> status;
    /// AT commands for the drone's port 5556 (one or more, each ending in CR).
    nodes::Output<std::string> at;
    /// Ask the drone to (re)start navdata: the 4-byte trigger to its port 5554.
    std::function<void()> navdata_trigger;
    /// A warning that is no device fault (a refused flight command).
    nodes::Output<bilateral_msgs::msg::Warning> warning;
    FaultOutputs faults;
  };

  /// Throws std::invalid_argument for a timeout <= 0.
  ArdroneLinkNode(const Config& cfg, Outputs out, nodes::Stamper stamp);

  /// Starts the link at t: navdata trigger, demo mode, landed.
  void start(double t);
  void on_cmd_vel(const geometry_msgs::msg::Twist& cmd, double t);
  void on_flight_command(const bilateral_msgs::msg::FlightCommand& c, double t);
  /// One 30 ms cycle of AT commands.
  void cycle(double t);
  /// A navdata datagram from the drone.
  void on_navdata(const uint8_t* data, std::size_t size, double t);
  /// The navdata watchdog; call after the cycle's navdata.
  void check(double t);
  /// The landing sent at shutdown (REF base, repeated: UDP may drop one).
  void land_on_exit();

  const protocols::ArdroneFlight& flight() const { return flight_; }
  uint64_t malformed() const { return nav_errors_; }
  uint64_t refused() const { return refused_; }
  uint64_t out_of_order() const { return nav_order_.stale(); }
  /// {"malformed":..,"out_of_order":..,"refused_commands":..}
  std::string stats_json() const;

 private:
  void send_demo_config();

  const Config cfg_;
  Outputs out_;
  nodes::Stamper stamp_;
  protocols::ArdroneFlight flight_;
  uint32_t seq_ = 0;
  geometry_msgs::msg::Twist cmd_;
  double cmd_t_ = -1e9;
  double last_trigger_ = 0, last_wdg_ = 0;
  core::StreamWatchdog nav_watch_;
  protocols::SequenceFilter nav_order_;
  uint32_t nav_errors_ = 0;
  uint32_t seq_before_loss_ = 0;  // the last navdata sequence before a loss (0: no loss pending)
  // The command whose COMMAND_UNCONFIRMED episode is open ("takeoff", "emergency", "reset"; "":
  // none): a take-off's ends when one succeeds, an edge's when navdata shows one.
  std::string open_unconfirmed_;
  uint64_t refused_ = 0;
};

}  // namespace bilateral::drivers
