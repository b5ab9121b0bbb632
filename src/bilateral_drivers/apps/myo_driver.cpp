// myo_driver: the socket and DDS shell of MyoPollerNode (bilateral_drivers/myo_poller_node.hpp,
// where the behaviour is): polls the thesis's Myo streamer (UDP "GET DATA" -> 100-byte reply) at
// 10 Hz and publishes /operator/myo, plus /operator/gesture events (reliable) on pose changes.
// Each cycle drains what waits before the request (late or stray replies), sends the request and
// hands every reply of the window to the node; faults go to /uav/warning with their reason and to
// the exit statistics.
#include <cstdio>
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/table_options.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/myo_poller_node.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "myo_driver";
  bd::ArgParser p("myo_driver",
                  "Myo streamer client (thesis appendix D): UDP GET DATA at 10 Hz -> /operator/myo and\n"
                  "/operator/gesture; DEVICE_LOST on /uav/warning while the streamer is silent.");
  const app::TableOptions options(p, drv::driver_param_table("myo_driver"));
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("myo_driver", [&] {
    const app::Params v = options.values();
    const std::string host = v.text("host");
    const int port = v.integer("port");
    const double rate = v.real("rate"), timeout = v.real("timeout");
    const sockaddr_in server = pr::UdpSocket::address(host, static_cast<uint16_t>(port));
    pr::UdpSocket sock("0.0.0.0", 0);
    bd::Node node(opts);
    app::DdsBinder binder(node);
    binder.serve_parameters("myo_driver", "", options.overrides());
    auto& poller = binder.bind<drv::MyoPollerNode>([&](drv::MyoPollerNode::Outputs o) {
      return std::make_unique<drv::MyoPollerNode>(drv::MyoPollerNode::Config{rate, timeout}, o, app::wall_stamp,
                                                  host + ":" + std::to_string(port), app::mono_now());
    });
    auto from_streamer = [&](const sockaddr_in& from) {
      return from.sin_addr.s_addr == server.sin_addr.s_addr && from.sin_port == server.sin_port;
    };
    uint8_t buf[512];  // a reply is 100 bytes; anything longer is malformed anyway
    sockaddr_in from{};
    // One poll: drain what waits (late or stray replies), request, read the window's replies.
    auto poll_cycle = [&] {
      long n;
      while ((n = sock.receive(buf, sizeof buf, 0, &from)) >= 0) {
        if (from_streamer(from))
          poller.on_waiting_reply(buf, static_cast<std::size_t>(n), app::mono_now());
        else
          poller.on_foreign_datagram(app::mono_now());
      }
      sock.send_to(server, pr::kMyoRequest, 8);
      // The reply to this request: the first within the window, then any already waiting.
      n = sock.receive(buf, sizeof buf, poller.window_ms(), &from);
      if (n < 0) poller.on_window_timeout();
      for (; n >= 0; n = sock.receive(buf, sizeof buf, 0, &from)) {
        if (from_streamer(from))
          poller.on_reply(buf, static_cast<std::size_t>(n), app::mono_now());
        else
          poller.on_foreign_datagram(app::mono_now());
      }
      poller.end_cycle(app::mono_now());
    };
    // Nothing subscribes here, so the node's lock may be held while the socket is waited on.
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 * poller.period())), [&] {
      binder.guard().run(poll_cycle);
      binder.announce_faults();
    });
    node.set_exit_stat("device", poller.stats_json());
    const auto& c = poller.counters();
    LOG_INFO("replies " << c.replies << ", malformed " << c.malformed << ", timeouts " << c.timeouts << ", late "
                        << c.late);
    return 0;
  });
}
