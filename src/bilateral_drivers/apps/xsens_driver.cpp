// xsens_driver: the XSens MVN network stream (UDP; MVN's default port 9763, the thesis used
// 25114) -> the right hand of the 23-segment model of one character (--character) on
// /operator/right_hand and, with its orientation, /operator/right_hand_pose, transformed into the
// map frame (map = offset + scale * R(yaw) * (x, y)). Every documented datagram type is either
// converted (01 Euler, 02 quaternion, 03 point positions: the mean of the segment's points) or
// skipped as not used (meta data, scaling, joint angles, kinematics, time code, ...); samples
// split over several datagrams are reassembled; datagrams up to UDP's maximum are read. Faults
// (silence, the character or segment absent, malformed datagrams) go to /uav/warning with their
// reason and to the exit statistics.
#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <sstream>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/sequence_filter.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "xsens_driver";
  std::string bind = "0.0.0.0";
  int port = pr::kMvnDefaultPort, segment = pr::kMvnRightHand, character = 0;
  double scale = 1.0, yaw = 0.0, ox = 0.0, oy = 0.0, timeout = 1.0;
  bd::ArgParser p("xsens_driver", "XSens MVN network stream -> /operator/right_hand and _pose (map frame).");
  p.option("--bind", "IPV4", "address to listen on (default 0.0.0.0: the MVN PC sends to us)", &bind);
  p.option("--port", "PORT", "UDP port (default 9763, MVN's; the thesis used 25114)", &port);
  p.option("--character", "ID", "MVN character ID of the operator (default 0; others on the port are ignored)",
           &character);
  p.option("--segment", "ID", "segment to publish (default 11: right hand)", &segment);
  p.option("--scale", "FACTOR", "stream units to metres (default 1; 0.01 for a stream in cm, the spec's unit)", &scale);
  p.option("--yaw", "RAD", "rotation of the MVN frame into the map frame (default 0)", &yaw);
  p.option("--offset-x", "M", "map x of the MVN origin (default 0)", &ox);
  p.option("--offset-y", "M", "map y of the MVN origin (default 0)", &oy);
  p.option("--timeout", "SECONDS", "silence before DEVICE_LOST (default 1)", &timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("xsens_driver", [&] {
    if (character < 0 || character > 255) throw std::runtime_error("--character must be 0..255");
    if (!(scale > 0)) throw std::runtime_error("--scale must be positive");
    pr::UdpSocket sock(bind, static_cast<uint16_t>(port));
    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::PointStamped> hand_pub(node, bd::topics::kRightHand);
    bd::Publisher<geometry_msgs::msg::PoseStamped> pose_pub(node, bd::topics::kRightHandPose);
    drv::DeviceWarnings warn(node, "xsens_driver");
    uint64_t datagrams = 0, samples = 0, published = 0, not_used = 0, other_character = 0, without_segment = 0;
    pr::SequenceFilter order;
    pr::MvnSampleAssembler assembler;
    const double start = app::mono_now();
    double last_datagram = -1;
    bilateral::core::StreamWatchdog hand_watch(timeout, start);  // armed: a port that never streams is lost
    std::set<int> characters_seen;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Quaterniond to_map(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    std::vector<uint8_t> buf(pr::kMvnMaxDatagram + 1);
    while (!bd::shutdown_requested()) {
      const long n = sock.receive(buf.data(), buf.size(), 100);
      const double t = app::mono_now();
      if (n >= 0) {
        ++datagrams;
        last_datagram = t;
        std::string why;
        const auto d = pr::parse_mvn(buf.data(), static_cast<std::size_t>(n), &why);
        if (!d) {
          if (warn.fault(DeviceFault::MalformedData, t, "malformed MVN datagram dropped: " + why))
            LOG_WARN("dropped a malformed MVN datagram (" << why << ")");
        } else if (!d->pose) {
          ++not_used;  // documented, not a pose: skipped
        } else if (d->character != character) {
          ++other_character;
          characters_seen.insert(d->character);
        } else if (const auto sample = assembler.add(*d)) {
          characters_seen.insert(d->character);
          if (order.check(static_cast<int64_t>(sample->sample)) == pr::SequenceFilter::Verdict::Stale) continue;
          ++samples;
          // Type 03 carries points (ID = 256 * segment + local point): the segment's point mean.
          Eigen::Vector3d pos(0, 0, 0);
          int found = 0;
          const pr::MvnItem* with_orientation = nullptr;
          for (const auto& it : sample->items) {
            const int seg = sample->type == 3 ? it.id / 256 : it.id;
            if (seg != segment) continue;
            pos += Eigen::Vector3d(it.x, it.y, it.z);
            ++found;
            if (it.has_orientation) with_orientation = &it;
          }
          if (found == 0) {
            ++without_segment;
            continue;
          }
          pos /= found;
          if (hand_watch.feed(t) == bilateral::core::StreamWatchdog::Edge::Back)
            warn.cleared(DeviceFault::NoData, "MVN stream back");
          const double x = scale * pos.x(), y = scale * pos.y();
          const Eigen::Vector3d map(ox + c * x - s * y, oy + s * x + c * y, scale * pos.z());
          geometry_msgs::msg::PointStamped ps;
          ps.header(app::header());
          ps.point(app::point({map.x(), map.y()}, map.z()));
          hand_pub.publish(ps);
          if (with_orientation) {
            const Eigen::Quaterniond q = to_map * Eigen::Quaterniond(with_orientation->qw, with_orientation->qx,
                                                                     with_orientation->qy, with_orientation->qz)
                                                      .normalized();
            geometry_msgs::msg::PoseStamped pose;
            pose.header(ps.header());
            pose.pose().position(ps.point());
            pose.pose().orientation().w(q.w());
            pose.pose().orientation().x(q.x());
            pose.pose().orientation().y(q.y());
            pose.pose().orientation().z(q.z());
            pose_pub.publish(pose);
          }
          ++published;
        }
      }
      if (!hand_watch.fresh(t) && t - start > timeout) {
        if (last_datagram >= 0 && t - last_datagram <= timeout) {
          std::ostringstream os;
          os << "MVN datagrams arrive on port " << port << " but none with segment " << segment << " of character "
             << character << " (characters seen:";
          for (int ch : characters_seen) os << " " << ch;
          if (characters_seen.empty()) os << " none";
          os << ")";
          if (warn.fault(DeviceFault::ItemAbsent, t, os.str())) LOG_WARN(os.str());
        } else if (hand_watch.check(t) == bilateral::core::StreamWatchdog::Edge::Lost) {
          order.forget();  // it may come back counting from anywhere
          LOG_WARN("no MVN data on port " << port << " for " << timeout << " s");
          warn.fault(DeviceFault::NoData, t, "XSens MVN stream silent on port " + std::to_string(port));
        }
      }
    }
    std::ostringstream stats;
    stats << "{\"datagrams\":" << datagrams << ",\"samples\":" << samples << ",\"published\":" << published
          << ",\"not_used\":" << not_used << ",\"other_character\":" << other_character
          << ",\"without_segment\":" << without_segment << ",\"incomplete\":" << assembler.incomplete()
          << ",\"out_of_order\":" << order.stale() << "}";
    node.set_exit_stat("device", stats.str());
    LOG_INFO("MVN: " << stats.str() << "; faults " << warn.log().json());
    return 0;
  });
}
