// optitrack_driver: a NatNet client (unicast by default; --multicast GROUP joins Motive's
// multicast stream instead, a LAN configuration that tests never use). Connects on the command
// port (1510), learns the stream version from the server info (again after every reconnect),
// keeps the unicast subscription alive (NAT_KEEPALIVE every second), accepts frames of data on
// the data port (1511) and on the command socket (servers that answer the CONNECT's address),
// and publishes the configured rigid body as /uav/state: full orientation, velocity from the
// frames' own timestamps (low-pass filtered), Y-up streams turned Z-up with --up-axis y.
// Device faults (no server, server silent, body absent, wrong up axis, malformed packets,
// unsupported version) go to /uav/warning with their reason and to the exit statistics.
#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <sstream>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/sequence_filter.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "optitrack_driver";
  std::string server = "127.0.0.1", bind = "0.0.0.0", up_axis = "z";
  int command_port = pr::kNatNetCommandPort, data_port = pr::kNatNetDataPort, body = 1;
  double timeout = 1.0, alpha = 0.3;
  std::string multicast;
  bd::ArgParser p("optitrack_driver",
                  "NatNet client (OptiTrack Motive, NatNet 2.0 to 4.x): a rigid body -> /uav/state.");
  p.option("--server", "IPV4", "the Motive PC (default 127.0.0.1)", &server);
  p.option("--command-port", "PORT", "Motive's command port (default 1510)", &command_port);
  p.option("--data-port", "PORT", "local port Motive streams to (default 1511)", &data_port);
  p.option("--bind", "IPV4", "local address for the data port (default 0.0.0.0)", &bind);
  p.option("--rigid-body", "ID", "streaming ID of the UAV's rigid body (default 1)", &body);
  p.option("--up-axis", "z|y",
           "Motive's streaming up axis (default z; Motive's own default is y: Y-up is turned into the\n"
           "map's Z-up by (x, y, z) -> (x, -z, y))",
           &up_axis);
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
    if (up_axis != "z" && up_axis != "y") throw std::runtime_error("--up-axis must be z or y, not '" + up_axis + "'");
    if (!(timeout > 0)) throw std::runtime_error("--timeout must be positive");
    const bool y_up = up_axis == "y";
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
    bd::Publisher<nav_msgs::msg::Odometry> state_pub(node, bd::topics::kState);
    drv::DeviceWarnings warn(node, "optitrack_driver");
    const std::string where = server + ":" + std::to_string(command_port);

    pr::NatNetVersion version;
    bool have_version = false, have_prev = false, body_present = false;
    bilateral::core::StreamWatchdog frame_watch(timeout);  // lost only once frames came
    std::string unsupported;                               // why the server's version cannot be parsed ("" = it can)
    const double start = app::mono_now();
    double last_body_t = start, last_connect = -1e9, last_keepalive = start, info_t = -1;
    double prev_ts = 0, tilted_since = -1;
    int32_t last_frame = 0;
    uint64_t frames = 0, gaps = 0, untracked = 0, published = 0, before_version = 0, on_command_socket = 0;
    pr::SequenceFilter order;
    Eigen::Vector3d prev_pos(0, 0, 0), vel(0, 0, 0);
    std::set<int32_t> bodies_seen;

    auto on_frame = [&](const uint8_t* buf, std::size_t n, double t) {
      if (!have_version) {
        ++before_version;  // the layout depends on the version: wait for the server info
        return;
      }
      if (!unsupported.empty()) {
        warn.fault(DeviceFault::UnsupportedVersion, t, unsupported);
        return;
      }
      std::string why;
      const auto f = pr::parse_frame(buf, n, version, &why);
      if (!f) {
        if (warn.fault(DeviceFault::MalformedData, t, "malformed NatNet frame dropped: " + why))
          LOG_WARN("dropped a malformed NatNet packet (" << why << ")");
        return;
      }
      const auto verdict = order.check(f->frame);
      if (verdict == pr::SequenceFilter::Verdict::Stale) return;  // late: counted by the filter
      if (verdict == pr::SequenceFilter::Verdict::Restarted) {
        LOG_WARN("frame numbers restarted at " << f->frame << " (Motive restarted?)");
        last_frame = f->frame - 1;
        have_prev = false;
      }
      if (frames > 0 && f->frame > last_frame + 1) gaps += static_cast<uint64_t>(f->frame - last_frame - 1);
      last_frame = f->frame;
      ++frames;
      if (frame_watch.feed(t) == bilateral::core::StreamWatchdog::Edge::Back) {
        warn.cleared(DeviceFault::NoData, "OptiTrack stream back");
      }
      for (const auto& b : f->bodies) {
        bodies_seen.insert(b.id);
        if (b.id != body) continue;
        last_body_t = t;
        if (!body_present) {
          body_present = true;
          LOG_INFO("rigid body " << body << " in the stream");
        }
        if (!b.tracking_valid) {
          ++untracked;
          have_prev = false;  // no velocity across a tracking loss
          continue;
        }
        Eigen::Vector3d pos(b.x, b.y, b.z);
        Eigen::Quaterniond q(b.qw, b.qx, b.qy, b.qz);
        if (y_up) {  // +90 deg about x: (x, y, z)_yup -> (x, -z, y); the rotation axis likewise
          pos = Eigen::Vector3d(b.x, -b.z, b.y);
          q = Eigen::Quaterniond(b.qw, b.qx, -b.qz, b.qy);
        }
        q.normalize();
        // A quadrotor flies level: its up axis far from the configured one, or a position under
        // the floor, means the stream's up axis is another one.
        const double tilt_deg = std::acos(std::clamp((q * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180 / M_PI;
        if (tilt_deg > 60 || pos.z() < -0.25) {
          if (tilted_since < 0) tilted_since = t;
          if (t - tilted_since > 1.0) {
            std::ostringstream os;
            os << "rigid body " << body << " is " << std::lround(tilt_deg) << " deg from the configured up axis ("
               << up_axis << ") at height " << pos.z() << " m for over 1 s: is Motive streaming "
               << (y_up ? "Z-up? (drop --up-axis y)" : "Y-up, its default? (--up-axis y)");
            if (warn.fault(DeviceFault::WrongUpAxis, t, os.str())) LOG_WARN(os.str());
          }
        } else {
          tilted_since = -1;
        }
        const double dt = f->timestamp_s - prev_ts;  // Motive's frame clock, not packet arrival
        if (have_prev && dt > 0 && dt < 1.0) vel = (1 - alpha) * vel + alpha * (pos - prev_pos) / dt;
        prev_pos = pos;
        prev_ts = f->timestamp_s;
        have_prev = true;
        bilateral::core::UavState s;
        s.position = pos;
        s.velocity = vel;
        s.yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
        auto o = app::to_odometry(s, app::stamp_now());
        o.pose().pose().orientation().x(q.x());
        o.pose().pose().orientation().y(q.y());
        o.pose().pose().orientation().z(q.z());
        o.pose().pose().orientation().w(q.w());
        state_pub.publish(o);
        ++published;
      }
    };

    auto on_packet = [&](const uint8_t* buf, long n, double t, bool command_socket) {
      if (n < 0) return;
      const std::size_t size = static_cast<std::size_t>(n);
      const int id = pr::natnet_message_id(buf, size);
      if (id == pr::kNatServerInfo) {
        std::string why;
        const auto v = pr::parse_server_info(buf, size, &why);
        if (!v) {
          warn.fault(DeviceFault::MalformedData, t, "malformed NatNet server info: " + why);
          return;
        }
        if (!have_version || v->major != version.major || v->minor != version.minor) {
          LOG_INFO("Motive streams NatNet " << int(v->major) << "." << int(v->minor));
          have_prev = false;  // another server: no velocity across it
        }
        version = *v;
        have_version = true;
        if (info_t < 0) info_t = t;
        unsupported = pr::natnet_version_supported(version);
        if (!unsupported.empty() && warn.fault(DeviceFault::UnsupportedVersion, t, unsupported)) LOG_ERROR(unsupported);
      } else if (id == pr::kNatFrameOfData) {
        if (command_socket) ++on_command_socket;
        on_frame(buf, size, t);
      } else if (id >= 0 && !command_socket) {
        warn.fault(DeviceFault::MalformedData, t,
                   "unexpected NatNet message " + std::to_string(id) + " on the data port");
      }
    };

    while (!bd::shutdown_requested()) {
      const double t = app::mono_now();
      if (!frame_watch.fresh(t) && t - last_connect > 1.0) {  // (re)connect
        last_connect = t;
        const auto c = pr::encode_connect();
        cmd.send_to(cmd_addr, c.data(), c.size());
        if (frame_watch.check(t) == bilateral::core::StreamWatchdog::Edge::Lost) {
          order.forget();        // it may come back counting from anywhere
          have_version = false;  // and be another server: learn its version again
          info_t = -1;
          have_prev = false;
          warn.fault(DeviceFault::NoData, t,
                     "OptiTrack stream silent for " + std::to_string(timeout) +
                         " s; state feedback from mocap lost, reconnecting to " + where);
          LOG_WARN("no NatNet frames for " << timeout << " s: reconnecting");
        }
      }
      if (frames == 0 && t - start > timeout) {
        if (!have_version)
          warn.fault(DeviceFault::NoAnswer, t, "no NatNet server answers at " + where);
        else if (t - info_t > timeout)
          warn.fault(DeviceFault::NoData, t,
                     "Motive at " + where +
                         " answers but streams no frames (streaming off, "
                         "or frames sent elsewhere?)");
      }
      if (frames > 0 && t - last_body_t > timeout && frame_watch.fresh(t)) {
        std::ostringstream os;
        os << "rigid body " << body << " absent from the stream; bodies present:";
        for (int32_t id : bodies_seen) os << " " << id;
        if (bodies_seen.empty()) os << " none";
        if (warn.fault(DeviceFault::ItemAbsent, t, os.str())) LOG_WARN(os.str());
        body_present = false;
      }
      if (have_version && t - last_keepalive >= 1.0) {  // unicast subscriptions expire without it
        last_keepalive = t;
        const auto k = pr::encode_keepalive();
        cmd.send_to(cmd_addr, k.data(), k.size());
      }
      uint8_t buf[65536];
      long n;
      while ((n = cmd.receive(buf, sizeof buf, 0)) >= 0) on_packet(buf, n, app::mono_now(), true);
      n = data.receive(buf, sizeof buf, 5);
      on_packet(buf, n, app::mono_now(), false);
    }
    std::ostringstream stats;
    stats << "{\"frames\":" << frames << ",\"published\":" << published << ",\"gaps\":" << gaps
          << ",\"out_of_order\":" << order.stale() << ",\"untracked\":" << untracked
          << ",\"before_version\":" << before_version << ",\"on_command_socket\":" << on_command_socket
          << ",\"natnet\":\""
          << (have_version ? std::to_string(version.major) + "." + std::to_string(version.minor) : "") << "\"}";
    node.set_exit_stat("device", stats.str());
    LOG_INFO("NatNet: " << stats.str() << "; faults " << warn.log().json());
    return 0;
  });
}
