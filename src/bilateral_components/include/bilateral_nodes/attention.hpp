// One supervisor's attention over a fleet (operator_sim --fleet): at most one UAV is served at a
// time, the others wait in the order they first asked. Each UAV's OperatorSimNode asks while it
// has something to do (a target to select and see taken up, a help cue to answer, r_s to raise
// again) and lets go when it has nothing; only the UAV served acts and streams the operator's
// hand and Myo. Thread-safe: the nodes run under their own binders' locks.
#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::nodes {

class Attention {
 public:
  /// uav asks (again) to be served; true while it is the one served (and, with a gate, the
  /// gate lets it act).
  bool request(int uav) {
    std::function<bool(int)> gate;
    {
      std::lock_guard<std::mutex> l(m_);
      bool queued = false;
      for (int u : queue_) queued = queued || u == uav;
      if (!queued) queue_.push_back(uav);
      if (queue_.front() != uav) return false;
      gate = gate_;
    }
    return !gate || gate(uav);
  }
  /// The UAV served acts only while ready(uav) holds: with one suit and Myo on a fleet's operator
  /// station, once the station supervises that UAV (operator_sim --fleet --devices).
  void set_gate(std::function<bool(int)> ready) {
    std::lock_guard<std::mutex> l(m_);
    gate_ = std::move(ready);
  }
  /// uav needs nothing now: it leaves the queue, and the next one is served.
  void release(int uav) {
    std::lock_guard<std::mutex> l(m_);
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (*it != uav) continue;
      if (it == queue_.begin()) ++handovers_;
      queue_.erase(it);
      return;
    }
  }
  /// The UAV served now, -1 when nobody asks.
  int served() const {
    std::lock_guard<std::mutex> l(m_);
    return queue_.empty() ? -1 : queue_.front();
  }
  /// How many times a served UAV let go (each service that ended).
  int handovers() const {
    std::lock_guard<std::mutex> l(m_);
    return handovers_;
  }

 private:
  mutable std::mutex m_;
  std::deque<int> queue_;
  int handovers_ = 0;
  std::function<bool(int)> gate_;
};

/// The simulated supervisor's hand on a fleet's operator station (operator_sim --fleet
/// --devices, docs/components.md "A fleet's operator station"): while the UAV it serves is not
/// the one the station supervises, it double-taps, the pose held kHoldS so the Myo streamer's
/// 10 Hz poll sees it, then rests kSettleS for the station's answer before it taps again. Once the
/// station answers, the served UAV's own pose is shown at once (a fingers-spread made then must
/// not be hidden by the rest).
class StationTaps {
 public:
  static constexpr double kHoldS = 0.3, kSettleS = 0.6;
  /// The pose the Myo shows at t instead of the served UAV's node (a Gesture_Constants value:
  /// DOUBLE_TAP or REST), or none. served and supervised are 0-based, -1 for none or not known.
  std::optional<uint8_t> pose(int served, int supervised, double t) {
    if (t < tap_end_) return kDoubleTap;
    if (served < 0 || supervised < 0 || served == supervised) return std::nullopt;  // the UAV's own pose
    if (t < settled_) return kRest;
    tap_end_ = t + kHoldS;
    settled_ = tap_end_ + kSettleS;
    ++taps_;
    return kDoubleTap;
  }
  /// A tap is held at t: the served UAV waits until it ends (its own pose would not be shown).
  bool tapping(double t) const { return t < tap_end_; }
  int taps() const { return taps_; }

 private:
  static constexpr uint8_t kRest = bilateral_msgs::msg::Gesture_Constants::REST;
  static constexpr uint8_t kDoubleTap = bilateral_msgs::msg::Gesture_Constants::DOUBLE_TAP;
  double tap_end_ = -1, settled_ = -1;
  int taps_ = 0;
};

}  // namespace bilateral::nodes
