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
#include "bilateral_drivers/device_warning.hpp"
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
  std::string bind = "0.0.0.0";
  int port = pr::kMvnDefaultPort, segment = pr::kMvnRightHand, character = 0;
  std::string unit = "per-type";
  double yaw = 0.0, ox = 0.0, oy = 0.0, timeout = 1.0;
  bd::ArgParser p("xsens_driver", "XSens MVN network stream -> /operator/right_hand and _pose (map frame).");
  p.option("--bind", "IPV4", "address to listen on (default 0.0.0.0: the MVN PC sends to us)", &bind);
  p.option("--port", "PORT", "UDP port (default 9763, MVN's; the thesis used 25114)", &port);
  p.option("--character", "ID", "MVN character ID of the operator (default 0; others on the port are ignored)",
           &character);
  p.option("--segment", "ID", "segment to publish (default 11: right hand)", &segment);
  p.option("--unit", "per-type|m|cm",
           "unit of the stream's positions (default per-type: type 02 in m, types 01 and 03 in cm, as\n"
           "Xsens's own parser reads MVN Studio's stream; m or cm for every type)",
           &unit);
  p.option("--yaw", "RAD", "rotation of the MVN frame into the map frame (default 0)", &yaw);
  p.option("--offset-x", "M", "map x of the MVN origin (default 0)", &ox);
  p.option("--offset-y", "M", "map y of the MVN origin (default 0)", &oy);
  p.option("--timeout", "SECONDS", "silence before DEVICE_LOST (default 1)", &timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("xsens_driver", [&] {
    if (character < 0 || character > 255) throw bilateral::io::ConfigError("--character", "", "must be 0..255");
    const auto u = drv::XsensStreamNode::parse_unit(unit);
    if (!u) throw bilateral::io::ConfigError("--unit", "", "must be per-type, m or cm, not '" + unit + "'");
    if (!(timeout > 0)) throw bilateral::io::ConfigError("--timeout", "", "must be positive");
    pr::UdpSocket sock(bind, static_cast<uint16_t>(port));
    bd::Node node(opts);
    app::DdsBinder binder(node);
    auto& stream = binder.bind<drv::XsensStreamNode>([&](drv::XsensStreamNode::Outputs o) {
      return std::make_unique<drv::XsensStreamNode>(
          drv::XsensStreamNode::Config{port, character, segment, *u, yaw, ox, oy, timeout}, o, app::wall_stamp,
          app::mono_now());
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
