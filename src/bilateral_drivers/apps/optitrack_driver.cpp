// optitrack_driver: the socket and DDS shell of NatNetClientNode
// (bilateral_drivers/natnet_client_node.hpp, where the behaviour is): a NatNet client (unicast by
// default; --multicast GROUP joins Motive's multicast stream instead, a LAN configuration that
// tests never use). It owns the command socket (to Motive's port 1510) and the data port (1511),
// hands every datagram to the node and sends what the node asks for; the rigid body goes out as
// /uav/state, device faults to /uav/warning with their reason and to the exit statistics.

#include <memory>
#include <string>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_drivers/natnet_client_node.hpp"
#include "bilateral_drivers/natnet_receive.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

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
    if (!(alpha > 0 && alpha <= 1)) throw bilateral::io::ConfigError("--velocity-filter", "", "must be in (0, 1]");
    if (up_axis != "z" && up_axis != "y")
      throw bilateral::io::ConfigError("--up-axis", "", "must be z or y, not '" + up_axis + "'");
    if (!(timeout > 0)) throw bilateral::io::ConfigError("--timeout", "", "must be positive");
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
    app::DdsBinder binder(node);
    auto& client = binder.bind<drv::NatNetClientNode>([&](drv::NatNetClientNode::Outputs o) {
      o.command = [&](const std::vector<uint8_t>& packet) { cmd.send_to(cmd_addr, packet.data(), packet.size()); };
      return std::make_unique<drv::NatNetClientNode>(
          drv::NatNetClientNode::Config{body, y_up, alpha, timeout, server + ":" + std::to_string(command_port)}, o,
          app::wall_stamp, app::mono_now());
    });
    std::vector<uint8_t> buf(65536);
    while (!bd::shutdown_requested()) {
      // Nothing subscribes here, so the node's lock may be held while the sockets are waited on.
      binder.guard().run([&] {
        client.tick(app::mono_now());
        drv::natnet_receive_turn(client, cmd, data, 5, app::mono_now, buf);
      });
      binder.announce_faults();
    }
    node.set_exit_stat("device", client.stats_json());
    LOG_INFO("NatNet: " << client.stats_json());
    return 0;
  });
}
