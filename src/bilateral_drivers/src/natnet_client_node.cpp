#include "bilateral_drivers/natnet_client_node.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bilateral_app/convert.hpp"
#include "bilateral_dds/log.hpp"

namespace bilateral::drivers {

namespace pr = protocols;
using pr::DeviceFault;

namespace {
const NatNetClientNode::Config& checked(const NatNetClientNode::Config& c) {
  if (!(c.velocity_alpha > 0 && c.velocity_alpha <= 1))
    throw std::invalid_argument("the NatNet velocity filter factor must be in (0, 1]");
  if (!(c.timeout_s > 0)) throw std::invalid_argument("the NatNet stream timeout must be positive");
  return c;
}
}  // namespace

NatNetClientNode::NatNetClientNode(const Config& cfg, Outputs out, nodes::Stamper stamp, double t0)
    : cfg_(checked(cfg)),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      start_(t0),
      frame_watch_(cfg.timeout_s),
      last_body_t_(t0),
      last_keepalive_(t0) {}

void NatNetClientNode::tick(double t) {
  if (!frame_watch_.fresh(t) && t - last_connect_ > 1.0) {  // (re)connect
    last_connect_ = t;
    out_.command(pr::encode_connect());
    if (frame_watch_.check(t) == core::StreamWatchdog::Edge::Lost) {
      order_.forget();        // it may come back counting from anywhere
      have_version_ = false;  // and be another server: learn its version again
      info_t_ = -1;
      have_prev_ = false;
      out_.faults.fault(DeviceFault::NoData, t,
                        "OptiTrack stream silent for " + std::to_string(cfg_.timeout_s) +
                            " s; state feedback from mocap lost, reconnecting to " + cfg_.where,
                        1);
      LOG_WARN("no NatNet frames for " << cfg_.timeout_s << " s: reconnecting");
    }
  }
  if (n_.frames == 0 && t - start_ > cfg_.timeout_s) {
    if (!have_version_)
      out_.faults.fault(DeviceFault::NoAnswer, t, "no NatNet server answers at " + cfg_.where, 1);
    else if (t - info_t_ > cfg_.timeout_s)
      out_.faults.fault(
          DeviceFault::NoData, t,
          "Motive at " + cfg_.where + " answers but streams no frames (streaming off, or frames sent elsewhere?)", 1);
  }
  if (n_.frames > 0 && t - last_body_t_ > cfg_.timeout_s && frame_watch_.fresh(t)) {
    std::ostringstream os;
    os << "rigid body " << cfg_.rigid_body << " absent from the stream; bodies present:";
    for (int32_t id : bodies_seen_) os << " " << id;
    if (bodies_seen_.empty()) os << " none";
    if (out_.faults.fault(DeviceFault::ItemAbsent, t, os.str(), 1)) LOG_WARN(os.str());
    body_present_ = false;
  }
  if (have_version_ && t - last_keepalive_ >= 1.0) {  // unicast subscriptions expire without it
    last_keepalive_ = t;
    out_.command(pr::encode_keepalive());
  }
}

void NatNetClientNode::on_packet(const uint8_t* data, std::size_t size, double t, bool command_socket) {
  const int id = pr::natnet_message_id(data, size);
  if (id == pr::kNatServerInfo) {
    on_server_info(data, size, t);
  } else if (id == pr::kNatFrameOfData) {
    if (command_socket) ++n_.on_command_socket;
    on_frame(data, size, t);
  } else if (id >= 0 && !command_socket) {
    out_.faults.fault(DeviceFault::MalformedData, t,
                      "unexpected NatNet message " + std::to_string(id) + " on the data port", 1);
  }
}

void NatNetClientNode::on_server_info(const uint8_t* data, std::size_t size, double t) {
  std::string why;
  const auto v = pr::parse_server_info(data, size, &why);
  if (!v) {
    out_.faults.fault(DeviceFault::MalformedData, t, "malformed NatNet server info: " + why, 1);
    return;
  }
  if (!have_version_ || v->major != version_.major || v->minor != version_.minor) {
    LOG_INFO("Motive streams NatNet " << int(v->major) << "." << int(v->minor));
    have_prev_ = false;  // another server: no velocity across it
  }
  version_ = *v;
  have_version_ = true;
  if (info_t_ < 0) info_t_ = t;
  unsupported_ = pr::natnet_version_supported(version_);
  if (!unsupported_.empty() && out_.faults.fault(DeviceFault::UnsupportedVersion, t, unsupported_, 1))
    LOG_ERROR(unsupported_);
}

void NatNetClientNode::on_frame(const uint8_t* data, std::size_t size, double t) {
  if (!have_version_) {
    ++n_.before_version;  // the layout depends on the version: wait for the server info
    return;
  }
  if (!unsupported_.empty()) {
    out_.faults.fault(DeviceFault::UnsupportedVersion, t, unsupported_, 1);
    return;
  }
  std::string why;
  const auto f = pr::parse_frame(data, size, version_, &why);
  if (!f) {
    if (out_.faults.fault(DeviceFault::MalformedData, t, "malformed NatNet frame dropped: " + why, 1))
      LOG_WARN("dropped a malformed NatNet packet (" << why << ")");
    return;
  }
  const auto verdict = order_.check(f->frame);
  if (verdict == pr::SequenceFilter::Verdict::Stale) return;  // late: counted by the filter
  if (verdict == pr::SequenceFilter::Verdict::Restarted) {
    LOG_WARN("frame numbers restarted at " << f->frame << " (Motive restarted?)");
    last_frame_ = f->frame - 1;
    have_prev_ = false;
  }
  if (n_.frames > 0 && f->frame > last_frame_ + 1) n_.gaps += static_cast<uint64_t>(f->frame - last_frame_ - 1);
  last_frame_ = f->frame;
  ++n_.frames;
  if (frame_watch_.feed(t) == core::StreamWatchdog::Edge::Back)
    out_.faults.cleared(DeviceFault::NoData, "OptiTrack stream back");
  for (const auto& b : f->bodies) {
    bodies_seen_.insert(b.id);
    // Streams before 2.6 carry no frame time: arrival time is the only clock there.
    if (b.id == cfg_.rigid_body) on_body(b, f->has_timestamp ? f->timestamp_s : t, t);
  }
}

void NatNetClientNode::on_body(const pr::NatNetRigidBody& b, double timestamp_s, double t) {
  last_body_t_ = t;
  if (!body_present_) {
    body_present_ = true;
    LOG_INFO("rigid body " << cfg_.rigid_body << " in the stream");
  }
  if (!b.tracking_valid) {
    ++n_.untracked;
    have_prev_ = false;  // no velocity across a tracking loss
    return;
  }
  Eigen::Vector3d pos(b.x, b.y, b.z);
  Eigen::Quaterniond q(b.qw, b.qx, b.qy, b.qz);
  if (cfg_.y_up) {  // +90 deg about x: (x, y, z)_yup -> (x, -z, y); the rotation axis likewise
    pos = Eigen::Vector3d(b.x, -b.z, b.y);
    q = Eigen::Quaterniond(b.qw, b.qx, -b.qz, b.qy);
  }
  q.normalize();
  // A quadrotor flies level: its up axis far from the configured one, or a position under the
  // floor, means the stream's up axis is another one.
  const double tilt_deg = std::acos(std::clamp((q * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180 / M_PI;
  if (tilt_deg > 60 || pos.z() < -0.25) {
    if (tilted_since_ < 0) tilted_since_ = t;
    if (t - tilted_since_ > 1.0) {
      wrong_axis_ = true;  // from now on the states are wrong: withheld until the pose is plausible again
      std::ostringstream os;
      os << "rigid body " << cfg_.rigid_body << " is " << std::lround(tilt_deg) << " deg from the configured up axis ("
         << (cfg_.y_up ? "y" : "z") << ") at height " << pos.z() << " m for over 1 s: is Motive streaming "
         << (cfg_.y_up ? "Z-up? (drop --up-axis y)" : "Y-up, its default? (--up-axis y)");
      if (out_.faults.fault(DeviceFault::WrongUpAxis, t, os.str(), 1)) LOG_WARN(os.str());
    }
  } else {
    tilted_since_ = -1;
    if (wrong_axis_) {
      wrong_axis_ = false;
      out_.faults.cleared(DeviceFault::WrongUpAxis, "rigid body " + std::to_string(cfg_.rigid_body) + " level again");
    }
  }
  // A state in the wrong frame would steer the UAV wrongly: none is better. Withheld from the
  // first implausible pose on (a quadrotor tilted over 60 deg, or under the floor, is no state
  // to fly by either), reported once it has lasted 1 s.
  if (wrong_axis_ || tilted_since_ >= 0) {
    ++n_.withheld;
    have_prev_ = false;
    return;
  }
  const double yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  const double dt = timestamp_s - prev_ts_;  // Motive's frame clock, not packet arrival
  if (!have_prev_) {
    // After a tracking loss, a restart or another server the old estimate says nothing: the
    // filter starts again from the first measured difference (0 until there is one).
    vel_.setZero();
    yaw_rate_ = 0;
    vel_started_ = false;
  } else if (dt > 0 && dt < 1.0) {
    const Eigen::Vector3d v = (pos - prev_pos_) / dt;
    const double w = std::remainder(yaw - prev_yaw_, 2 * M_PI) / dt;  // unwrapped across +-pi
    const double a = vel_started_ ? cfg_.velocity_alpha : 1.0;
    vel_ = (1 - a) * vel_ + a * v;
    yaw_rate_ = (1 - a) * yaw_rate_ + a * w;
    vel_started_ = true;
  }
  prev_pos_ = pos;
  prev_yaw_ = yaw;
  prev_ts_ = timestamp_s;
  have_prev_ = true;
  core::UavState s;
  s.position = pos;
  s.velocity = vel_;
  s.yaw = yaw;
  s.yaw_rate = yaw_rate_;
  auto o = app::to_odometry(s, stamp_(t));
  o.pose().pose().orientation().x(q.x());
  o.pose().pose().orientation().y(q.y());
  o.pose().pose().orientation().z(q.z());
  o.pose().pose().orientation().w(q.w());
  out_.state(o);
  ++n_.published;
}

std::string NatNetClientNode::version() const {
  return have_version_ ? std::to_string(version_.major) + "." + std::to_string(version_.minor) : "";
}

std::string NatNetClientNode::stats_json() const {
  std::ostringstream stats;
  stats << "{\"frames\":" << n_.frames << ",\"published\":" << n_.published << ",\"gaps\":" << n_.gaps
        << ",\"out_of_order\":" << order_.stale() << ",\"untracked\":" << n_.untracked
        << ",\"before_version\":" << n_.before_version << ",\"on_command_socket\":" << n_.on_command_socket
        << ",\"withheld\":" << n_.withheld << ",\"natnet\":\"" << version() << "\"}";
  return stats.str();
}

}  // namespace bilateral::drivers
