#include "bilateral_drivers/myo_poller_node.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "bilateral_dds/log.hpp"

namespace bilateral::drivers {

using protocols::DeviceFault;

namespace {
const MyoPollerNode::Config& checked(const MyoPollerNode::Config& c) {
  if (!(c.rate_hz > 0 && c.rate_hz <= 100)) throw std::invalid_argument("the Myo poll rate must be in (0, 100] Hz");
  if (!(c.timeout_s > 0)) throw std::invalid_argument("the Myo streamer timeout must be positive");
  return c;
}
}  // namespace

MyoPollerNode::MyoPollerNode(const Config& cfg, Outputs out, nodes::Stamper stamp, std::string where, double t0)
    : cfg_(checked(cfg)),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      where_(std::move(where)),
      watch_(cfg.timeout_s, t0) {}  // armed at t0: a streamer that never answers is lost too

int MyoPollerNode::window_ms() const { return static_cast<int>(500 / cfg_.rate_hz); }

void MyoPollerNode::on_waiting_reply(const uint8_t* data, std::size_t size, double t) {
  const auto r = parse(data, size, t);
  if (!r) return;
  if (unanswered_ > 0) {  // the answer to a request whose window passed without one: late, not wrong
    --unanswered_;
    ++n_.late;
    if (late_) ++n_.superseded;
    late_ = r;
    out_.faults.fault(
        DeviceFault::LateReplies, t,
        "Myo streamer replies after their " + std::to_string(window_ms()) + " ms window (published one period late)",
        1);
  } else {  // no request is waiting for it: a duplicate or a reply to someone else's request
    ++n_.stray;
    out_.faults.fault(DeviceFault::LateReplies, t, "stray Myo streamer reply discarded (no request waiting)", 1);
  }
}

void MyoPollerNode::on_foreign_datagram(double t) {
  ++n_.other_senders;
  out_.faults.fault(DeviceFault::MalformedData, t,
                    "datagram from another sender than the Myo streamer at " + where_ + " dropped", 1);
}

std::optional<protocols::MyoSample> MyoPollerNode::parse(const uint8_t* data, std::size_t size, double t) {
  std::string why;
  auto r = protocols::parse_myo_reply(data, size, &why);
  if (!r) {
    ++n_.malformed;
    if (out_.faults.fault(DeviceFault::MalformedData, t, "malformed Myo streamer reply dropped: " + why, 1))
      LOG_WARN("dropped a malformed reply (" << why << ")");
  }
  return r;
}

void MyoPollerNode::on_reply(const uint8_t* data, std::size_t size, double t) {
  const auto r = parse(data, size, t);
  if (!r) return;
  if (newest_) ++n_.superseded;
  newest_ = r;
}

void MyoPollerNode::on_window_timeout() { ++n_.timeouts; }

void MyoPollerNode::end_cycle(double t) {
  // This window's own reply is the freshest; else the previous request's late answer.
  std::optional<protocols::MyoSample> sample = newest_ ? newest_ : late_;
  if (newest_ && late_) ++n_.superseded;
  unanswered_ = newest_ ? 0 : std::min(unanswered_ + 1, 2);  // older than two periods is stale anyway
  newest_.reset();
  late_.reset();
  if (sample) {
    ++n_.replies;
    if (watch_.feed(t) == core::StreamWatchdog::Edge::Back) {
      LOG_INFO("Myo streamer back");
      out_.faults.cleared(DeviceFault::NoData, "Myo streamer answering again");
    }
    publish(*sample, t);
  }
  if (watch_.check(t) == core::StreamWatchdog::Edge::Lost) {
    LOG_WARN("no valid reply from the Myo streamer at " << where_ << " for " << cfg_.timeout_s << " s");
    out_.faults.fault(DeviceFault::NoData, t, "Myo streamer silent at " + where_, 1);
  }
}

void MyoPollerNode::publish(const protocols::MyoSample& s, double t) {
  bilateral_msgs::msg::MyoState m;
  m.header().stamp(stamp_(t));
  m.header().frame_id("map");
  m.pose(s.pose);
  m.arm(s.arm);
  m.unlocked(s.unlocked);
  m.roll(s.roll);
  m.pitch(s.pitch);
  m.yaw(s.yaw);
  m.on_arm(s.on_arm);
  if (have_pose_ && s.pose != last_pose_) {  // the event first, so no handler of the state misses it
    bilateral_msgs::msg::Gesture g;
    g.header(m.header());
    g.gesture(s.pose);
    g.previous(last_pose_);
    g.event_number(++events_);
    g.source("myo");
    out_.gesture(g);
  }
  out_.myo(m);
  last_pose_ = s.pose;
  have_pose_ = true;
}

std::string MyoPollerNode::stats_json() const {
  return "{\"replies\":" + std::to_string(n_.replies) + ",\"malformed\":" + std::to_string(n_.malformed) +
         ",\"timeouts\":" + std::to_string(n_.timeouts) + ",\"late\":" + std::to_string(n_.late) +
         ",\"superseded\":" + std::to_string(n_.superseded) + ",\"stray\":" + std::to_string(n_.stray) +
         ",\"other_senders\":" + std::to_string(n_.other_senders) + "}";
}

}  // namespace bilateral::drivers
