#include "bilateral_nodes/supervision_router.hpp"

#include <stdexcept>
#include <utility>

#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {

namespace GC = bilateral_msgs::msg::Gesture_Constants;
namespace SU = bilateral_msgs::msg::SupervisedUav_Constants;

SupervisionRouter::SupervisionRouter(std::vector<std::string> fleet, Stamper stamp)
    : fleet_(std::move(fleet)), stamp_(std::move(stamp)), uavs_(fleet_.size()) {
  if (fleet_.empty() || fleet_.size() > kMaxFleet)
    throw std::invalid_argument("a fleet of 1 to " + std::to_string(kMaxFleet) + " UAVs (the armband taps up to " +
                                std::to_string(kMaxFleet) + "), not " + std::to_string(fleet_.size()));
}

void SupervisionRouter::attach_station(StationOutputs out) {
  std::lock_guard<std::mutex> l(m_);
  station_ = std::move(out);
}

void SupervisionRouter::attach_uav(std::size_t k, UavOutputs out) {
  std::lock_guard<std::mutex> l(m_);
  uavs_.at(k).out = std::move(out);
}

void SupervisionRouter::start(double t) {
  std::lock_guard<std::mutex> l(m_);
  supervise(supervised_, SU::BY_START, t);
}

void SupervisionRouter::send_gesture(Uav& u, uint8_t gesture, const std::string& source, double t) {
  bilateral_msgs::msg::Gesture g;
  g.header().stamp(stamp_(t));
  g.gesture(gesture);
  g.previous(u.pose);
  g.event_number(++u.events);
  g.source(source);
  u.pose = gesture;
  ++n_.gestures_routed;
  if (u.out.gesture) u.out.gesture(g);
}

void SupervisionRouter::supervise(std::size_t k, uint8_t reason, double t) {
  if (reason != SU::BY_START) {
    Uav& left = uavs_[supervised_];
    // A pose held for the UAV left (a fist adjusting its r_s) ends there, at its level.
    if (left.pose != GC::REST && k != supervised_) send_gesture(left, GC::REST, "supervision_router", t);
    ++switch_number_;
    ++n_.switches;
  }
  supervised_ = k;
  bilateral_msgs::msg::SupervisedUav s;
  s.header().stamp(stamp_(t));
  s.index(static_cast<uint8_t>(k + 1));
  s.uav(fleet_[k]);
  s.fleet_size(static_cast<uint8_t>(fleet_.size()));
  s.reason(reason);
  s.switch_number(switch_number_);
  LOG_INFO("supervising " << fleet_[k] << " (" << (k + 1) << " of " << fleet_.size() << ")");
  if (station_.supervised) station_.supervised(s);
}

void SupervisionRouter::on_gesture(const bilateral_msgs::msg::Gesture& g, double t) {
  std::lock_guard<std::mutex> l(m_);
  if (g.gesture() == GC::DOUBLE_TAP) {
    supervise((supervised_ + 1) % fleet_.size(), SU::BY_GESTURE, t);
    return;
  }
  // The rest after the double tap tells the UAV now supervised nothing it does not know.
  if (g.gesture() == GC::REST && uavs_[supervised_].pose == GC::REST) return;
  send_gesture(uavs_[supervised_], g.gesture(), g.source(), t);
}

void SupervisionRouter::on_myo(const bilateral_msgs::msg::MyoState& m) {
  std::lock_guard<std::mutex> l(m_);
  ++n_.myo_routed;
  if (uavs_[supervised_].out.myo) uavs_[supervised_].out.myo(m);
}

void SupervisionRouter::on_hand(const geometry_msgs::msg::PointStamped& h) {
  std::lock_guard<std::mutex> l(m_);
  ++n_.hands_routed;
  if (uavs_[supervised_].out.hand) uavs_[supervised_].out.hand(h);
}

void SupervisionRouter::on_request(const bilateral_msgs::msg::SupervisedUav& r, double t) {
  std::lock_guard<std::mutex> l(m_);
  if (r.index() < 1 || r.index() > fleet_.size()) {
    ++n_.requests_refused;
    LOG_WARN("a request to supervise UAV " << int(r.index()) << " refused: the fleet has " << fleet_.size());
    return;
  }
  const std::size_t k = r.index() - 1u;
  if (k != supervised_) supervise(k, SU::BY_GUI, t);
}

void SupervisionRouter::on_cue(std::size_t k, const bilateral_msgs::msg::HapticCue& c) {
  std::lock_guard<std::mutex> l(m_);
  bilateral_msgs::msg::HapticCue out = c;
  out.uav(static_cast<uint8_t>(k + 1));
  out.cue_number(++cue_number_);
  ++n_.cues_forwarded;
  if (station_.cue) station_.cue(out);
}

std::size_t SupervisionRouter::supervised() const {
  std::lock_guard<std::mutex> l(m_);
  return supervised_;
}

SupervisionRouter::Counters SupervisionRouter::counters() const {
  std::lock_guard<std::mutex> l(m_);
  return n_;
}

SupervisionStationNode::SupervisionStationNode(std::shared_ptr<SupervisionRouter> router, Outputs out)
    : router_(std::move(router)) {
  router_->attach_station(std::move(out));
}

SupervisedUavNode::SupervisedUavNode(std::shared_ptr<SupervisionRouter> router, std::size_t k, Outputs out)
    : router_(std::move(router)), k_(k) {
  router_->attach_uav(k_, std::move(out));
}

}  // namespace bilateral::nodes
