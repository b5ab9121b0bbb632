#include "bilateral_drivers/xsens_stream_node.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bilateral_dds/log.hpp"

namespace bilateral::drivers {

using protocols::DeviceFault;

namespace {
const XsensStreamNode::Config& checked(const XsensStreamNode::Config& c) {
  if (c.character < 0 || c.character > 255) throw std::invalid_argument("the MVN character must be 0..255");
  if (!(c.timeout_s > 0)) throw std::invalid_argument("the MVN stream timeout must be positive");
  return c;
}
}  // namespace

double XsensStreamNode::metres_per_unit(Unit u, int type) {
  switch (u) {
    case Unit::Metres:
      return 1.0;
    case Unit::Centimetres:
      return 0.01;
    case Unit::PerType:
      break;
  }
  return type == 2 ? 1.0 : 0.01;
}

std::optional<XsensStreamNode::Unit> XsensStreamNode::parse_unit(const std::string& s) {
  if (s == "per-type") return Unit::PerType;
  if (s == "m") return Unit::Metres;
  if (s == "cm") return Unit::Centimetres;
  return std::nullopt;
}

XsensStreamNode::XsensStreamNode(const Config& cfg, Outputs out, nodes::Stamper stamp, double t0)
    : cfg_(checked(cfg)),
      out_(std::move(out)),
      stamp_(std::move(stamp)),
      start_(t0),
      hand_watch_(cfg.timeout_s, t0),  // armed: a port that never streams is lost
      to_map_(Eigen::AngleAxisd(cfg.yaw, Eigen::Vector3d::UnitZ())) {}

void XsensStreamNode::on_datagram(const uint8_t* data, std::size_t size, double t) {
  ++n_.datagrams;
  last_datagram_ = t;
  std::string why;
  const auto d = protocols::parse_mvn(data, size, &why);
  if (!d) {
    if (out_.faults.fault(DeviceFault::MalformedData, t, "malformed MVN datagram dropped: " + why, 1))
      LOG_WARN("dropped a malformed MVN datagram (" << why << ")");
  } else if (!d->pose) {
    ++n_.not_used;  // documented, not a pose: skipped
  } else if (d->character != cfg_.character) {
    ++n_.other_character;
    characters_seen_.insert(d->character);
  } else if (const auto sample = assembler_.add(*d)) {
    characters_seen_.insert(d->character);
    if (order_.check(static_cast<int64_t>(sample->sample)) != protocols::SequenceFilter::Verdict::Stale)
      on_sample(*sample, t);
  }
}

void XsensStreamNode::on_sample(const protocols::MvnSampleAssembler::Sample& sample, double t) {
  ++n_.samples;
  // Type 03 carries points (ID = 256 * segment + local point): the segment's point mean.
  Eigen::Vector3d pos(0, 0, 0);
  int found = 0;
  const protocols::MvnItem* with_orientation = nullptr;
  for (const auto& it : sample.items) {
    const int seg = sample.type == 3 ? it.id / 256 : it.id;
    if (seg != cfg_.segment) continue;
    pos += Eigen::Vector3d(it.x, it.y, it.z);
    ++found;
    if (it.has_orientation) with_orientation = &it;
  }
  if (found == 0) {
    ++n_.without_segment;
    return;
  }
  pos /= found;
  if (hand_watch_.feed(t) == core::StreamWatchdog::Edge::Back)
    out_.faults.cleared(DeviceFault::NoData, "MVN stream back");
  // Positions in the other unit are no positions: reported with the fix, never published. Two
  // tests, one per direction: a hand farther from the suit's origin than anyone walks in a lab
  // (a cm stream read as m), and a whole body smaller or larger than a person (a full-body
  // sample's segments spanning under kMinBodySpanM: an m stream read as cm; or over
  // kMaxBodySpanM).
  const double scale = metres_per_unit(cfg_.unit, sample.type);
  const char* read_in = scale == 1.0 ? "m" : "cm";
  const char* fix = scale == 1.0 ? "cm? --unit cm" : "m? --unit m";
  auto implausible = [&](const std::string& what) {
    ++n_.implausible;
    const std::string text = what + ", not published (is the stream in " + fix + ")";
    if (out_.faults.fault(DeviceFault::ImplausibleValue, t, text, 1)) LOG_WARN(text);
    implausible_ = true;
  };
  if ((scale * pos).cwiseAbs().maxCoeff() > kMaxReachM) {
    std::ostringstream os;
    os << "MVN segment " << cfg_.segment << " of a type 0" << sample.type << " sample at (" << pos.x() << ", "
       << pos.y() << ", " << pos.z() << ") read in " << read_in << ": over " << kMaxReachM << " m from the origin";
    implausible(os.str());
    return;
  }
  if (sample.items.size() >= kMinItemsForSpan) {
    Eigen::AlignedBox3d box;
    for (const auto& it : sample.items) box.extend(Eigen::Vector3d(it.x, it.y, it.z));
    const double span = scale * box.diagonal().norm();
    if (span < kMinBodySpanM || span > kMaxBodySpanM) {
      std::ostringstream os;
      os << "the " << sample.items.size() << " items of a type 0" << sample.type << " sample read in " << read_in
         << " span " << span << " m: no person is " << (span < kMinBodySpanM ? "under " : "over ")
         << (span < kMinBodySpanM ? kMinBodySpanM : kMaxBodySpanM) << " m";
      implausible(os.str());
      return;
    }
  }
  if (implausible_) {
    implausible_ = false;
    out_.faults.cleared(DeviceFault::ImplausibleValue, "MVN positions plausible again");
  }
  const double c = std::cos(cfg_.yaw), s = std::sin(cfg_.yaw);
  const double x = scale * pos.x(), y = scale * pos.y();
  geometry_msgs::msg::PointStamped ps;
  ps.header().stamp(stamp_(t));
  ps.header().frame_id("map");
  ps.point().x(cfg_.offset_x + c * x - s * y);
  ps.point().y(cfg_.offset_y + s * x + c * y);
  ps.point().z(scale * pos.z());
  out_.hand(ps);
  if (with_orientation) {
    const Eigen::Quaterniond q = to_map_ * Eigen::Quaterniond(with_orientation->qw, with_orientation->qx,
                                                              with_orientation->qy, with_orientation->qz)
                                               .normalized();
    geometry_msgs::msg::PoseStamped pose;
    pose.header(ps.header());
    pose.pose().position(ps.point());
    pose.pose().orientation().w(q.w());
    pose.pose().orientation().x(q.x());
    pose.pose().orientation().y(q.y());
    pose.pose().orientation().z(q.z());
    out_.pose(pose);
  }
  ++n_.published;
}

void XsensStreamNode::check(double t) {
  if (hand_watch_.fresh(t) || t - start_ <= cfg_.timeout_s) return;
  if (last_datagram_ >= 0 && t - last_datagram_ <= cfg_.timeout_s) {
    std::ostringstream os;
    os << "MVN datagrams arrive on port " << cfg_.port << " but none with segment " << cfg_.segment << " of character "
       << cfg_.character << " (characters seen:";
    for (int ch : characters_seen_) os << " " << ch;
    if (characters_seen_.empty()) os << " none";
    os << ")";
    if (out_.faults.fault(DeviceFault::ItemAbsent, t, os.str(), 1)) LOG_WARN(os.str());
  } else if (hand_watch_.check(t) == core::StreamWatchdog::Edge::Lost) {
    order_.forget();  // it may come back counting from anywhere
    LOG_WARN("no MVN data on port " << cfg_.port << " for " << cfg_.timeout_s << " s");
    out_.faults.fault(DeviceFault::NoData, t, "XSens MVN stream silent on port " + std::to_string(cfg_.port), 1);
  }
}

std::string XsensStreamNode::stats_json() const {
  std::ostringstream stats;
  stats << "{\"datagrams\":" << n_.datagrams << ",\"samples\":" << n_.samples << ",\"published\":" << n_.published
        << ",\"not_used\":" << n_.not_used << ",\"other_character\":" << n_.other_character
        << ",\"without_segment\":" << n_.without_segment << ",\"incomplete\":" << assembler_.incomplete()
        << ",\"out_of_order\":" << order_.stale() << ",\"restarts\":" << order_.restarts()
        << ",\"implausible\":" << n_.implausible << "}";
  return stats.str();
}

}  // namespace bilateral::drivers
