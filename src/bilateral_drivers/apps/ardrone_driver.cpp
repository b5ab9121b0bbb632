// ardrone_driver: the socket and DDS shell of ArdroneLinkNode
// (bilateral_drivers/ardrone_link_node.hpp, where the behaviour is): /uav/cmd_vel (ardrone_autonomy
// convention) -> AR.Drone 2.0 AT commands on UDP 5556 every 30 ms; navdata (UDP 5554, demo mode,
// checksum checked) -> /uav/drone_status. /uav/flight_command (reliable) asks for take-off,
// landing, emergency or its reset. Safe behaviour: hover (PCMD flag 0) when cmd_vel stops
// arriving and whenever the drone is not meant to fly; land on request and on SIGINT/SIGTERM;
// DEVICE_LOST while navdata is silent, with the navdata trigger re-sent every second.
#include <memory>
#include <string>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/table_options.hpp"
#include "bilateral_drivers/ardrone_link_node.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_protocols/ardrone.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "ardrone_driver";
  bd::ArgParser p("ardrone_driver",
                  "AR.Drone 2.0 driver: /uav/cmd_vel -> AT*PCMD (30 ms), navdata -> /uav/drone_status.\n"
                  "/uav/flight_command: take-off, land, emergency, reset. Hovers when cmd_vel stops; lands\n"
                  "on request and on SIGINT/SIGTERM.");
  const app::TableOptions options(p, drv::driver_param_table("ardrone_driver"));
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("ardrone_driver", [&] {
    const app::Params v = options.values();
    const std::string host = v.text("host");
    const int at_port = v.integer("at_port"), nav_port = v.integer("navdata_port");
    const sockaddr_in at_addr = pr::UdpSocket::address(host, static_cast<uint16_t>(at_port));
    const sockaddr_in nav_addr = pr::UdpSocket::address(host, static_cast<uint16_t>(nav_port));
    pr::UdpSocket at("0.0.0.0", 0), nav("0.0.0.0", 0);
    bd::Node node(opts);
    app::DdsBinder binder(node);
    binder.serve_parameters("ardrone_driver", "", options.overrides());
    const uint8_t trigger[4] = {1, 0, 0, 0};
    auto& link = binder.bind<drv::ArdroneLinkNode>([&](drv::ArdroneLinkNode::Outputs o) {
      o.at = [&](const std::string& cmds) {
        if (!cmds.empty()) at.send_to(at_addr, cmds.data(), cmds.size());
      };
      o.navdata_trigger = [&] { nav.send_to(nav_addr, trigger, sizeof trigger); };
      return std::make_unique<drv::ArdroneLinkNode>(
          drv::ArdroneLinkNode::Config{v.real("cmd_timeout"), v.real("navdata_timeout"), v.boolean("takeoff"), host}, o,
          app::wall_stamp);
    });
    std::vector<uint8_t> buf(4096);
    app::run_periodic(std::chrono::milliseconds(30), [&] {
      binder.guard().run([&] {
        const double t = app::mono_now();
        link.cycle(t);
        long n;
        while ((n = nav.receive(buf.data(), buf.size(), 0)) >= 0)
          link.on_navdata(buf.data(), static_cast<std::size_t>(n), t);
        link.check(t);
      });
      binder.announce_faults();
    });
    binder.guard().run([&] { link.land_on_exit(); });
    node.set_exit_stat("device", link.stats_json());
    LOG_INFO("landing sent; " << link.malformed() << " malformed and " << link.out_of_order()
                              << " out-of-order navdata datagram(s) dropped; " << link.refused()
                              << " flight command(s) refused");
    return 0;
  });
}
