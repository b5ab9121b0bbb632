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
#include "bilateral_app/table_options.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_drivers/driver_params.hpp"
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
  bd::ArgParser p("optitrack_driver",
                  "NatNet client (OptiTrack Motive, NatNet 2.0 to 4.x): a rigid body -> /uav/state.");
  const app::TableOptions options(p, drv::driver_param_table("optitrack_driver"));
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("optitrack_driver", [&] {
    const app::Params v = options.values();
    const std::string server = v.text("server"), bind = v.text("bind"), multicast = v.text("multicast");
    const int command_port = v.integer("command_port"), data_port = v.integer("data_port");
    const bool y_up = v.text("up_axis") == "y";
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
    binder.serve_parameters("optitrack_driver", "", options.overrides());
    auto& client = binder.bind<drv::NatNetClientNode>([&](drv::NatNetClientNode::Outputs o) {
      o.command = [&](const std::vector<uint8_t>& packet) { cmd.send_to(cmd_addr, packet.data(), packet.size()); };
      return std::make_unique<drv::NatNetClientNode>(
          drv::NatNetClientNode::Config{v.integer("rigid_body"), y_up, v.real("velocity_filter"), v.real("timeout"),
                                        server + ":" + std::to_string(command_port)},
          o, app::wall_stamp, app::mono_now());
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
