// The operator station of a fleet: one suit, one Myo and one armband serve whichever UAV the
// operator supervises (the "one operator station that selects which UAV it supervises").
// Bound at the station's own names (no namespace), SupervisionStationNode reads the devices'
// topics (/operator/gesture, /operator/myo, /operator/right_hand from myo_driver and
// xsens_driver) and the GUI's requests (/operator/supervise), and writes the armband's cues
// (/operator/haptic, to haptic_driver) and the choice (/operator/supervised, latched). Bound
// under each UAV's namespace, a SupervisedUavNode writes that UAV's operator topics
// (/uavK/operator/gesture, ...) and reads its feedback generator's cues (/uavK/operator/haptic).
// The SupervisionRouter they share decides:
//  - the devices' samples go to the supervised UAV only; the others hear nothing;
//  - a double tap (Gesture DOUBLE_TAP, not used by any component) supervises the next UAV,
//    cyclically; a GUI request supervises the UAV it names. A UAV left while the operator holds
//    a pose (a fist adjusting r_s) is sent REST first, so its adjustment ends where it was;
//  - every UAV's cue reaches the armband, supervised or not, carrying the UAV's index: the
//    armband taps that number before the pattern (firmware protocol version 2), so a help
//    request tells the operator which UAV asks and a double tap reaches it.
// Each UAV's gesture stream is numbered on its own (event_number counts that UAV's events, so
// its parameter handler sees no loss for the events another UAV got). Thread-safe: the binders
// of the station and of each UAV call it from their own threads.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class SupervisionRouter {
 public:
  /// The armband can tap up to eight UAVs' numbers (firmware PE_IDENTITY_MAX).
  static constexpr std::size_t kMaxFleet = 8;
  struct StationOutputs {
    Output<bilateral_msgs::msg::SupervisedUav> supervised;
    Output<bilateral_msgs::msg::HapticCue> cue;
  };
  struct UavOutputs {
    Output<bilateral_msgs::msg::Gesture> gesture;
    Output<bilateral_msgs::msg::MyoState> myo;
    Output<geometry_msgs::msg::PointStamped> hand;
  };
  struct Counters {
    uint64_t switches = 0;
    uint64_t gestures_routed = 0, myo_routed = 0, hands_routed = 0;
    uint64_t cues_forwarded = 0;
    uint64_t requests_refused = 0;  // a GUI request naming no UAV of the fleet
  };

  /// fleet: the UAVs' namespaces, 1 to kMaxFleet (std::invalid_argument otherwise).
  SupervisionRouter(std::vector<std::string> fleet, Stamper stamp);

  void attach_station(StationOutputs out);
  void attach_uav(std::size_t k, UavOutputs out);

  /// Announces the first UAV as supervised.
  void start(double t);
  void on_gesture(const bilateral_msgs::msg::Gesture& g, double t);
  void on_myo(const bilateral_msgs::msg::MyoState& m);
  void on_hand(const geometry_msgs::msg::PointStamped& h);
  void on_request(const bilateral_msgs::msg::SupervisedUav& r, double t);
  /// A cue of UAV k's feedback generator.
  void on_cue(std::size_t k, const bilateral_msgs::msg::HapticCue& c);

  std::size_t supervised() const;  // 0-based
  Counters counters() const;
  const std::vector<std::string>& fleet() const { return fleet_; }

 private:
  struct Uav {
    UavOutputs out;
    uint32_t events = 0;  // its own gesture stream's numbering
    uint8_t pose = 0;     // the last pose it was sent (Gesture_Constants)
  };
  void supervise(std::size_t k, uint8_t reason, double t);
  void send_gesture(Uav& u, uint8_t gesture, const std::string& source, double t);

  mutable std::mutex m_;
  const std::vector<std::string> fleet_;
  Stamper stamp_;
  StationOutputs station_;
  std::vector<Uav> uavs_;
  std::size_t supervised_ = 0;
  uint32_t switch_number_ = 0, cue_number_ = 0;
  Counters n_;
};

/// The station's side: the devices, the GUI's requests, the armband and the choice.
class SupervisionStationNode {
 public:
  static constexpr const char* kName = "supervision_router";
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kSupervised, &Outputs::supervised);
    b.output(topics::kHaptic, &Outputs::cue);
    b.input(topics::kGesture, &SupervisionStationNode::on_gesture);
    b.input(topics::kMyo, &SupervisionStationNode::on_myo);
    b.input(topics::kRightHand, &SupervisionStationNode::on_hand);
    b.input(topics::kSupervise, &SupervisionStationNode::on_request);
    b.startup(&SupervisionStationNode::start);
  }
  using Outputs = SupervisionRouter::StationOutputs;
  SupervisionStationNode(std::shared_ptr<SupervisionRouter> router, Outputs out);
  /// Its outputs (the binder's publishers) leave the router with it.
  ~SupervisionStationNode() { router_->attach_station({}); }
  SupervisionStationNode(const SupervisionStationNode&) = delete;
  SupervisionStationNode& operator=(const SupervisionStationNode&) = delete;

  void start(double t) { router_->start(t); }
  void on_gesture(const bilateral_msgs::msg::Gesture& g, double t) { router_->on_gesture(g, t); }
  void on_myo(const bilateral_msgs::msg::MyoState& m) { router_->on_myo(m); }
  void on_hand(const geometry_msgs::msg::PointStamped& h) { router_->on_hand(h); }
  void on_request(const bilateral_msgs::msg::SupervisedUav& r, double t) { router_->on_request(r, t); }

 private:
  std::shared_ptr<SupervisionRouter> router_;
};

/// One UAV's side, bound under its namespace: what the operator does for it, and its cues.
class SupervisedUavNode {
 public:
  static constexpr const char* kName = "supervision_relay";
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kGesture, &Outputs::gesture);
    b.output(topics::kMyo, &Outputs::myo);
    b.output(topics::kRightHand, &Outputs::hand);
    b.input(topics::kHaptic, &SupervisedUavNode::on_cue);
  }
  using Outputs = SupervisionRouter::UavOutputs;
  SupervisedUavNode(std::shared_ptr<SupervisionRouter> router, std::size_t k, Outputs out);
  ~SupervisedUavNode() { router_->attach_uav(k_, {}); }
  SupervisedUavNode(const SupervisedUavNode&) = delete;
  SupervisedUavNode& operator=(const SupervisedUavNode&) = delete;

  void on_cue(const bilateral_msgs::msg::HapticCue& c) { router_->on_cue(k_, c); }

 private:
  std::shared_ptr<SupervisionRouter> router_;
  std::size_t k_;
};

}  // namespace bilateral::nodes
