// myo_driver: polls the thesis's Myo streamer (UDP "GET DATA" -> 100-byte reply) at 10 Hz and
// publishes /operator/myo, plus /operator/gesture events (reliable) on pose changes. The
// protocol has no request IDs, so a reply cannot be matched to its request: before each request
// the socket is drained (anything waiting is a late or stray reply, discarded and counted), and of
// the replies within the request's window the newest is kept, so the lag is bounded by the
// window. Malformed, truncated or oversized replies are counted and dropped; a silent streamer (no
// valid reply for --timeout) raises DEVICE_LOST, cleared when it answers again; faults go to
// /uav/warning with their reason and to the exit statistics.
#include <cstdio>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "myo_driver";
  std::string host = "127.0.0.1";
  int port = pr::kMyoDefaultPort;
  double rate = 10, timeout = 1.0;
  bd::ArgParser p("myo_driver",
                  "Myo streamer client (thesis appendix D): UDP GET DATA at 10 Hz -> /operator/myo and\n"
                  "/operator/gesture; DEVICE_LOST on /uav/warning while the streamer is silent.");
  p.option("--host", "IPV4", "streamer address (the Windows PC; default 127.0.0.1)", &host);
  p.option("--port", "PORT", "streamer UDP port (default 5000)", &port);
  p.option("--rate", "HZ", "poll rate (default 10)", &rate);
  p.option("--timeout", "SECONDS", "silence before DEVICE_LOST (default 1)", &timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("myo_driver", [&] {
    if (port < 1 || port > 65535) throw std::runtime_error("--port must be 1..65535");
    if (!(rate > 0 && rate <= 100)) throw std::runtime_error("--rate must be in (0, 100]");
    const sockaddr_in server = pr::UdpSocket::address(host, static_cast<uint16_t>(port));
    pr::UdpSocket sock("0.0.0.0", 0);
    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::MyoState> myo_pub(node, bd::topics::kMyo);
    bd::Publisher<bilateral_msgs::msg::Gesture> gesture_pub(node, bd::topics::kGesture);
    drv::DeviceWarnings warn(node, "myo_driver");
    uint64_t good = 0, malformed = 0, timeouts = 0, late = 0, superseded = 0;
    uint32_t events = 0;
    uint8_t last_pose = 0;
    bool have_pose = false;
    // Armed at start: a streamer that never answers is lost too.
    bilateral::core::StreamWatchdog watch(timeout, app::mono_now());
    const int window_ms = static_cast<int>(500 / rate);
    auto from_streamer = [&](const sockaddr_in& from) {
      return from.sin_addr.s_addr == server.sin_addr.s_addr && from.sin_port == server.sin_port;
    };
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 / rate)), [&] {
      uint8_t buf[512];
      sockaddr_in from{};
      long n;
      uint64_t drained = 0;
      while ((n = sock.receive(buf, sizeof buf, 0, &from)) >= 0) drained += from_streamer(from) ? 1 : 0;
      if (drained > 0) {
        late += drained;
        warn.fault(DeviceFault::LateReplies, app::mono_now(),
                   std::to_string(drained) + " late or stray Myo streamer replies discarded before a request", drained);
      }
      sock.send_to(server, pr::kMyoRequest, 8);
      // The reply to this request: the first valid one within the window, then the newest of any
      // that are already waiting.
      std::optional<pr::MyoSample> s;
      n = sock.receive(buf, sizeof buf, window_ms, &from);
      double t = app::mono_now();
      if (n < 0) ++timeouts;
      while (n >= 0) {
        if (from_streamer(from)) {
          std::string why;
          auto r = n <= static_cast<long>(sizeof buf) ? pr::parse_myo_reply(buf, static_cast<std::size_t>(n), &why)
                                                      : std::nullopt;
          if (!r) {
            ++malformed;
            if (warn.fault(DeviceFault::MalformedData, t,
                           "malformed Myo streamer reply dropped: " + (why.empty() ? std::string("oversized") : why)))
              LOG_WARN("dropped a malformed reply (" << why << ")");
          } else {
            if (s) ++superseded;
            s = r;
          }
        }
        n = sock.receive(buf, sizeof buf, 0, &from);
      }
      t = app::mono_now();
      if (s) {
        ++good;
        if (watch.feed(t) == bilateral::core::StreamWatchdog::Edge::Back) {
          LOG_INFO("Myo streamer back");
          warn.cleared(DeviceFault::NoData, "Myo streamer answering again");
        }
        bilateral_msgs::msg::MyoState m;
        m.header(app::header());
        m.pose(s->pose);
        m.arm(s->arm);
        m.unlocked(s->unlocked);
        m.roll(s->roll);
        m.pitch(s->pitch);
        m.yaw(s->yaw);
        m.on_arm(s->on_arm);
        if (have_pose && s->pose != last_pose) {  // the event first, so no handler misses it
          bilateral_msgs::msg::Gesture g;
          g.header(m.header());
          g.gesture(s->pose);
          g.previous(last_pose);
          g.event_number(++events);
          g.source("myo");
          gesture_pub.publish(g);
        }
        myo_pub.publish(m);
        last_pose = s->pose;
        have_pose = true;
      }
      if (watch.check(t) == bilateral::core::StreamWatchdog::Edge::Lost) {
        LOG_WARN("no valid reply from the Myo streamer at " << host << ":" << port << " for " << timeout << " s");
        warn.fault(DeviceFault::NoData, t, "Myo streamer silent at " + host + ":" + std::to_string(port));
      }
    });
    node.set_exit_stat("device", "{\"replies\":" + std::to_string(good) +
                                     ",\"malformed\":" + std::to_string(malformed) +
                                     ",\"timeouts\":" + std::to_string(timeouts) + ",\"late\":" + std::to_string(late) +
                                     ",\"superseded\":" + std::to_string(superseded) + "}");
    LOG_INFO("replies " << good << ", malformed " << malformed << ", timeouts " << timeouts << ", late " << late);
    return 0;
  });
}
