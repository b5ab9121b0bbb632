// xsens_driver: the XSens MVN network stream (UDP; MVN's default port 9763, the thesis used
// 25114) -> the right hand of the 23-segment model on /operator/right_hand, transformed into
// the map frame (map = offset + scale * R(yaw) * (x, y)); malformed datagrams are counted and
// dropped; DEVICE_LOST after --timeout without a valid datagram.
#include <cmath>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/sequence_filter.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "xsens_driver";
  std::string bind = "0.0.0.0";
  int port = pr::kMvnDefaultPort, segment = pr::kMvnRightHand;
  double scale = 1.0, yaw = 0.0, ox = 0.0, oy = 0.0, timeout = 1.0;
  bd::ArgParser p("xsens_driver", "XSens MVN network stream -> /operator/right_hand (map frame).");
  p.option("--bind", "IPV4", "address to listen on (default 0.0.0.0: the MVN PC sends to us)", &bind);
  p.option("--port", "PORT", "UDP port (default 9763, MVN's; the thesis used 25114)", &port);
  p.option("--segment", "ID", "segment to publish (default 11: right hand)", &segment);
  p.option("--scale", "FACTOR", "MVN units to metres (default 1; 0.01 for MVN versions streaming cm)", &scale);
  p.option("--yaw", "RAD", "rotation of the MVN frame into the map frame (default 0)", &yaw);
  p.option("--offset-x", "M", "map x of the MVN origin (default 0)", &ox);
  p.option("--offset-y", "M", "map y of the MVN origin (default 0)", &oy);
  p.option("--timeout", "SECONDS", "silence before DEVICE_LOST (default 1)", &timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("xsens_driver", [&] {
    pr::UdpSocket sock(bind, static_cast<uint16_t>(port));
    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::PointStamped> hand_pub(node, "/operator/right_hand", bd::QosClass::StateStream);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, "/uav/warning", bd::QosClass::Event);
    uint64_t good = 0, malformed = 0;
    pr::SequenceFilter order;
    double last_good = app::mono_now();
    bool lost = false;
    const double c = std::cos(yaw), s = std::sin(yaw);
    while (!bd::shutdown_requested()) {
      uint8_t buf[2048];
      const long n = sock.receive(buf, sizeof buf, 100);
      const double t = app::mono_now();
      if (n >= 0) {
        std::string why;
        const auto d =
            n <= static_cast<long>(sizeof buf) ? pr::parse_mvn(buf, static_cast<std::size_t>(n), &why) : std::nullopt;
        if (!d) {
          ++malformed;
          LOG_WARN("dropped a malformed MVN datagram (" << (why.empty() ? "oversized" : why) << "); " << malformed
                                                        << " so far");
        } else if (order.check(d->sample) == pr::SequenceFilter::Verdict::Stale) {
          if (order.stale() <= 10 || order.stale() % 100 == 0)
            LOG_WARN("dropped out-of-order MVN sample " << d->sample << " (after " << order.last() << "); "
                                                        << order.stale() << " so far");
        } else {
          for (const auto& it : d->items) {
            if (it.id != segment) continue;
            ++good;
            last_good = t;
            if (lost) {
              lost = false;
              warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_INFO, false, {0, 0}, "xsens_driver",
                                                 "MVN stream back"));
            }
            geometry_msgs::msg::PointStamped ps;
            ps.header(app::header());
            const double x = scale * it.x, y = scale * it.y;
            ps.point(app::point({ox + c * x - s * y, oy + s * x + c * y}, scale * it.z));
            hand_pub.publish(ps);
          }
        }
      }
      if (!lost && t - last_good > timeout) {
        lost = true;
        order.forget();  // it may come back counting from anywhere
        LOG_WARN("no MVN data on port " << port << " for " << timeout << " s");
        warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_ERROR, true, {0, 0}, "xsens_driver",
                                           "XSens MVN stream silent on port " + std::to_string(port)));
      }
    }
    LOG_INFO("hand samples " << good << ", malformed datagrams " << malformed << ", out of order " << order.stale());
    return 0;
  });
}
