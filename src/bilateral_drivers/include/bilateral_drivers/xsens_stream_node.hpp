// xsens_driver's behaviour without DDS, sockets or a clock: the XSens MVN network stream of one
// character -> its hand (one segment) in the map frame (map = offset + R(yaw) * (x, y) in metres)
// and, when the stream carries it, the segment's orientation. Positions arrive in metres in type
// 02 and in centimetres in types 01 and 03: so Xsens's own parser reads them (its sample code's
// EULERPOSITIONSCALE = 100 for 01 and 03, none for 02; Xsens's ROS 2 driver feeds 02 straight
// into metres), while the streaming document says cm and the user manual metres for all; the
// unit is the user's choice (Unit::PerType by default, or one unit for every type), and a hand
// farther than kMaxReachM from the origin (the other unit) is reported, never published. Every documented datagram
// type is either converted (01 Euler, 02 quaternion, 03 point positions: the mean of the
// segment's points) or skipped as not used; split samples are reassembled, out-of-order samples
// dropped. Faults: malformed datagrams, datagrams arriving without the configured character or
// segment (ItemAbsent, naming the characters seen), silence (NoData, cleared when the hand is
// back). The shell (apps/xsens_driver.cpp) owns the socket: on_datagram() for each datagram,
// check() at least every 100 ms.
#pragma once
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"  // FaultOutputs and how the binders attach them
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"
#include "bilateral_protocols/device_faults.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/sequence_filter.hpp"

namespace bilateral::drivers {

// xsens_driver's parameters (its options and read-only parameters; core/param_decl.hpp).
namespace xsens_decl {
inline constexpr core::TextDecl bind{"bind", "0.0.0.0", "", "address to listen on (the MVN PC sends to us)"};
inline constexpr core::ParamDecl port = core::integer_param("port", protocols::kMvnDefaultPort, 1, 65535,
                                                            "UDP port (MVN's default; the thesis used 25114)");
inline constexpr core::ParamDecl character =
    core::integer_param("character", 0, 0, 255, "MVN character ID of the operator (others on the port are ignored)");
inline constexpr core::ParamDecl segment =
    core::integer_param("segment", protocols::kMvnRightHand, 1, 23, "segment to publish (11: right hand)");
inline constexpr core::TextDecl unit{
    "unit", "per-type", "per-type|m|cm",
    "unit of the stream's positions: per-type (type 02 in m, types 01 and 03 in cm, as Xsens's own "
    "parser reads MVN Studio's stream), or m or cm for every type"};
inline constexpr core::ParamDecl yaw = core::real_param("yaw", 0, -6.283185307179586, 6.283185307179586, "rad",
                                                        "rotation of the MVN frame into the map frame");
inline constexpr core::ParamDecl offset_x = core::real_param("offset_x", 0, -1e4, 1e4, "m", "map x of the MVN origin");
inline constexpr core::ParamDecl offset_y = core::real_param("offset_y", 0, -1e4, 1e4, "m", "map y of the MVN origin");
inline constexpr core::ParamDecl timeout = core::positive_param("timeout", 1, 60, "s", "silence before DEVICE_LOST");
}  // namespace xsens_decl

class XsensStreamNode {
 public:
  static constexpr const char* kName = "xsens_driver";
  /// Its DDS ports, the only place they are written (bilateral_nodes/ports.hpp); the shell
  /// keeps the device's sockets or serial port.
  template <class B>
  static void declare_ports(B& b) {
    b.output(nodes::topics::kRightHand, &Outputs::hand);
    b.output(nodes::topics::kRightHandPose, &Outputs::pose);
    b.faults(nodes::topics::kWarning, &Outputs::faults);
  }
  /// The unit of the stream's positions.
  enum class Unit {
    PerType,      // as Xsens's own parser reads them: type 02 in m, types 01 and 03 in cm
    Metres,       // every type in m (Xsens's user manual)
    Centimetres,  // every type in cm (the streaming protocol document)
  };
  /// Metres per stream unit of a pose datagram type (1, 2 or 3).
  static double metres_per_unit(Unit u, int type);
  /// "per-type", "m" or "cm"; nullopt for anything else.
  static std::optional<Unit> parse_unit(const std::string& s);

  struct Config {
    int port = static_cast<int>(xsens_decl::port.default_value);  // only named in warnings
    int character = static_cast<int>(xsens_decl::character.default_value);
    int segment = static_cast<int>(xsens_decl::segment.default_value);
    Unit unit = Unit::PerType;  // xsens_decl::unit's default
    double yaw = xsens_decl::yaw.default_value;
    double offset_x = xsens_decl::offset_x.default_value, offset_y = xsens_decl::offset_y.default_value;
    double timeout_s = xsens_decl::timeout.default_value;
  };
  struct Outputs {
    nodes::Output<geometry_msgs::msg::PointStamped> hand;
    nodes::Output<geometry_msgs::msg::PoseStamped> pose;
    FaultOutputs faults;
  };
  struct Counters {
    uint64_t datagrams = 0;        // every datagram, valid or not
    uint64_t samples = 0;          // complete, in-order samples of the character
    uint64_t published = 0;        // samples that carried the segment
    uint64_t not_used = 0;         // documented datagram types that are not poses
    uint64_t other_character = 0;  // pose datagrams of other characters
    uint64_t without_segment = 0;  // samples of the character without the segment
    uint64_t implausible = 0;      // samples in the other unit (hand beyond kMaxReachM, body span): not published
  };
  /// No hand in a lab is farther from the suit's origin (m): beyond it the unit is wrong.
  static constexpr double kMaxReachM = 20.0;
  /// A sample of at least this many items is a whole body (a full-body pose has 23 segments),
  /// and a person's segments span (the diagonal of their bounding box, m) at least
  /// kMinBodySpanM (crouched: head to feet) and at most kMaxBodySpanM (arms up, outstretched).
  static constexpr std::size_t kMinItemsForSpan = 10;
  static constexpr double kMinBodySpanM = 0.3;
  static constexpr double kMaxBodySpanM = 5.0;

  /// Throws std::invalid_argument for a character outside 0..255 or timeout <= 0.
  /// A port that never streams counts as silent timeout_s after t0.
  XsensStreamNode(const Config& cfg, Outputs out, nodes::Stamper stamp, double t0);

  void on_datagram(const uint8_t* data, std::size_t size, double t);
  /// Silence and absent-item checks.
  void check(double t);

  const Counters& counters() const { return n_; }
  /// The counters plus the reassembler's incomplete samples and the out-of-order ones.
  std::string stats_json() const;

 private:
  void on_sample(const protocols::MvnSampleAssembler::Sample& sample, double t);

  const Config cfg_;
  Outputs out_;
  nodes::Stamper stamp_;
  const double start_;
  double last_datagram_ = -1;
  core::StreamWatchdog hand_watch_;
  protocols::SequenceFilter order_;
  protocols::MvnSampleAssembler assembler_;
  std::set<int> characters_seen_;
  const Eigen::Quaterniond to_map_;
  Counters n_;
  bool implausible_ = false;  // the last sample with the segment was beyond kMaxReachM
};

}  // namespace bilateral::drivers
