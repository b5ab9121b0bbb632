// xsens_driver: the socket and DDS shell of XsensStreamNode (bilateral_drivers/xsens_stream_node.hpp,
// where the behaviour is): the XSens MVN network stream (UDP; MVN's default port 9763, the thesis used
// 25114) -> the right hand of the 23-segment model of one character (--character) on
// /operator/right_hand and, with its orientation, /operator/right_hand_pose, transformed into the
// map frame (map = offset + R(yaw) * (x, y), positions in the unit --unit names). Every documented datagram type is
// either converted (01 Euler, 02 quaternion, 03 point positions: the mean of the segment's points) or skipped as not
// used (meta data, scaling, joint angles, kinematics, time code, ...); samples split over several datagrams are
// reassembled; datagrams up to UDP's maximum are read. Faults (silence, the character or segment absent, malformed
// datagrams) go to /uav/warning with their reason and to the exit statistics.
#include <memory>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/table_options.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/xsens_stream_node.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "xsens_driver";
  bd::ArgParser p("xsens_driver", "XSens MVN network stream -> /operator/right_hand and _pose (map frame).");
  const app::TableOptions options(p, drv::driver_param_table("xsens_driver"));
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("xsens_driver", [&] {
    const app::Params v = options.values();
    const std::string bind = v.text("bind");
    const int port = v.integer("port");
    const auto u = drv::XsensStreamNode::parse_unit(v.text("unit"));  // one of the table's choices
    if (!u) throw std::logic_error("xsens_driver.unit choices and XsensStreamNode::parse_unit disagree");
    pr::UdpSocket sock(bind, static_cast<uint16_t>(port));
    bd::Node node(opts);
    app::DdsBinder binder(node);
    binder.serve_parameters("xsens_driver", "", options.overrides());
    auto& stream = binder.bind<drv::XsensStreamNode>([&](drv::XsensStreamNode::Outputs o) {
      return std::make_unique<drv::XsensStreamNode>(
          drv::XsensStreamNode::Config{port, v.integer("character"), v.integer("segment"), *u, v.real("yaw"),
                                       v.real("offset_x"), v.real("offset_y"), v.real("timeout")},
          o, app::wall_stamp, app::mono_now());
    });
    std::vector<uint8_t> buf(pr::kMvnMaxDatagram + 1);
    while (!bd::shutdown_requested()) {
      const long n = sock.receive(buf.data(), buf.size(), 100);
      binder.guard().run([&] {
        if (n >= 0) stream.on_datagram(buf.data(), static_cast<std::size_t>(n), app::mono_now());
        stream.check(app::mono_now());
      });
      binder.announce_faults();
    }
    node.set_exit_stat("device", stream.stats_json());
    LOG_INFO("MVN: " << stream.stats_json());
    return 0;
  });
}
