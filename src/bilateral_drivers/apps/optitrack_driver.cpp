// optitrack_driver: a NatNet client (unicast by default; --multicast GROUP joins Motive's
// multicast stream instead, a LAN configuration that tests never use). Connects on the command
// port (1510), learns the stream version from the server info, receives frames of data on the
// data port (1511), and publishes the configured rigid body as /uav/state at the mocap rate,
// with the velocity estimated from successive frames (low-pass filtered). Untracked frames are
// not published; frame gaps, malformed packets and silence (DEVICE_LOST) are counted/reported.
#include <cmath>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/sequence_filter.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "optitrack_driver";
  std::string server = "127.0.0.1", bind = "0.0.0.0";
  int command_port = pr::kNatNetCommandPort, data_port = pr::kNatNetDataPort, body = 1;
  double timeout = 1.0, alpha = 0.3;
  std::string multicast;
  bd::ArgParser p("optitrack_driver", "NatNet client (OptiTrack Motive): a rigid body -> /uav/state.");
  p.option("--server", "IPV4", "the Motive PC (default 127.0.0.1)", &server);
  p.option("--command-port", "PORT", "Motive's command port (default 1510)", &command_port);
  p.option("--data-port", "PORT", "local port Motive streams to (default 1511)", &data_port);
  p.option("--bind", "IPV4", "local address for the data port (default 0.0.0.0)", &bind);
  p.option("--rigid-body", "ID", "streaming ID of the UAV's rigid body (default 1)", &body);
  p.option("--timeout", "SECONDS", "silence before DEVICE_LOST and reconnecting (default 1)", &timeout);
  p.option("--multicast", "GROUP",
           "receive frames from this multicast group on --data-port, joined on the --bind interface\n"
           "(Motive's multicast mode; its default group is 239.255.42.99). Default: off (unicast)",
           &multicast);
  p.option("--velocity-filter", "ALPHA", "low-pass factor of the velocity estimate, (0, 1] (default 0.3)", &alpha);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("optitrack_driver", [&] {
    if (!(alpha > 0 && alpha <= 1)) throw std::runtime_error("--velocity-filter must be in (0, 1]");
    const sockaddr_in cmd_addr = pr::UdpSocket::address(server, static_cast<uint16_t>(command_port));
    pr::UdpSocket cmd("0.0.0.0", 0);
    // Multicast: bind the port on every interface (datagrams carry the group as destination),
    // shared with other NatNet clients on this host, and join the group on --bind.
    pr::UdpSocket data(multicast.empty() ? bind : "0.0.0.0", static_cast<uint16_t>(data_port), !multicast.empty());
    if (!multicast.empty()) {
      data.join_multicast(multicast, bind);
      LOG_INFO("joined multicast group " << multicast << " on " << bind << " port " << data_port);
    }
    bd::Node node(opts);
    bd::Publisher<nav_msgs::msg::Odometry> state_pub(node, "/uav/state", bd::QosClass::StateStream);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, "/uav/warning", bd::QosClass::Event);
    pr::NatNetVersion version;
    bool have_version = false, lost = false, have_prev = false;
    double last_frame_t = -1e9, last_connect = -1e9, prev_t = 0;
    int32_t last_frame = 0;
    uint64_t frames = 0, gaps = 0, malformed = 0, untracked = 0;
    pr::SequenceFilter order;
    Eigen::Vector3d prev_pos(0, 0, 0), vel(0, 0, 0);
    while (!bd::shutdown_requested()) {
      const double t = app::mono_now();
      if (t - last_frame_t > timeout && t - last_connect > 1.0) {  // (re)connect
        last_connect = t;
        const auto c = pr::encode_connect();
        cmd.send_to(cmd_addr, c.data(), c.size());
        if (!lost && frames > 0) {
          lost = true;
          order.forget();  // it may come back counting from anywhere
          LOG_WARN("no NatNet frames for " << timeout << " s: reconnecting");
          warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_ERROR, true, {0, 0}, "optitrack_driver",
                                             "OptiTrack stream silent; state feedback from mocap lost"));
        }
      }
      uint8_t buf[65536];
      long n = cmd.receive(buf, sizeof buf, 0);
      if (n > 0) {
        std::string why;
        if (const auto v = pr::parse_server_info(buf, static_cast<std::size_t>(n), &why)) {
          if (!have_version || v->major != version.major || v->minor != version.minor) {
            LOG_INFO("Motive streams NatNet " << int(v->major) << "." << int(v->minor));
          }
          version = *v;
          have_version = true;
        }
      }
      n = data.receive(buf, sizeof buf, 5);
      if (n < 0 || !have_version) continue;
      std::string why;
      const auto f = n <= static_cast<long>(sizeof buf)
                         ? pr::parse_frame(buf, static_cast<std::size_t>(n), version, &why)
                         : std::nullopt;
      if (!f) {
        ++malformed;
        LOG_WARN("dropped a malformed NatNet packet (" << why << "); " << malformed << " so far");
        continue;
      }
      const auto verdict = order.check(f->frame);
      if (verdict == pr::SequenceFilter::Verdict::Stale) {
        if (order.stale() <= 10 || order.stale() % 100 == 0)
          LOG_WARN("dropped out-of-order frame " << f->frame << " (after " << last_frame << "); " << order.stale()
                                                 << " so far");
        continue;
      }
      if (verdict == pr::SequenceFilter::Verdict::Restarted) {
        LOG_WARN("frame numbers restarted at " << f->frame << " (Motive restarted?)");
        last_frame = f->frame - 1;
      }
      const double now = app::mono_now();
      if (frames > 0 && f->frame > last_frame + 1) gaps += static_cast<uint64_t>(f->frame - last_frame - 1);
      last_frame = f->frame;
      ++frames;
      last_frame_t = now;
      if (lost) {
        lost = false;
        warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_INFO, false, {0, 0}, "optitrack_driver",
                                           "OptiTrack stream back"));
      }
      for (const auto& b : f->bodies) {
        if (b.id != body) continue;
        if (!b.tracking_valid) {
          ++untracked;
          have_prev = false;  // no velocity across a tracking loss
          continue;
        }
        const Eigen::Vector3d pos(b.x, b.y, b.z);
        if (have_prev && now > prev_t) vel = (1 - alpha) * vel + alpha * (pos - prev_pos) / (now - prev_t);
        prev_pos = pos;
        prev_t = now;
        have_prev = true;
        bilateral::core::UavState s;
        s.position = pos;
        s.velocity = vel;
        s.yaw = std::atan2(2.0 * (b.qw * b.qz + b.qx * b.qy), 1.0 - 2.0 * (b.qy * b.qy + b.qz * b.qz));
        state_pub.publish(app::to_odometry(s, app::stamp_now()));
      }
    }
    LOG_INFO("frames " << frames << ", gaps " << gaps << ", malformed " << malformed << ", out of order "
                       << order.stale() << ", untracked " << untracked);
    return 0;
  });
}
