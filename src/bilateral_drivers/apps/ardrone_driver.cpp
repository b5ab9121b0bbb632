// ardrone_driver: /uav/cmd_vel (ardrone_autonomy convention) -> AR.Drone 2.0 AT commands on
// UDP 5556 every 30 ms; navdata (UDP 5554, demo mode, checksum checked) -> /uav/drone_status.
// /uav/flight_command (reliable) asks for take-off, landing, emergency or its reset.
// Safe behaviour: hover (PCMD flag 0) when cmd_vel stops arriving and whenever the drone is not
// meant to fly; land on request and on SIGINT/SIGTERM; DEVICE_LOST while navdata is silent,
// with the navdata trigger re-sent every second.
#include <cmath>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_core/stream_watchdog.hpp"
#include "bilateral_drivers/device_warning.hpp"
#include "bilateral_protocols/ardrone.hpp"
#include "bilateral_protocols/ardrone_flight.hpp"
#include "bilateral_protocols/sequence_filter.hpp"
#include "bilateral_protocols/udp.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace pr = bilateral::protocols;
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace FC = bilateral_msgs::msg::FlightCommand_Constants;
namespace DS = bilateral_msgs::msg::DroneStatus_Constants;
namespace drv = bilateral::drivers;
using pr::DeviceFault;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "ardrone_driver";
  std::string host = "192.168.1.1";
  int at_port = pr::kArdroneAtPort, nav_port = pr::kArdroneNavdataPort;
  double cmd_timeout = 0.3, nav_timeout = 1.0;
  bool takeoff = false;
  bd::ArgParser p("ardrone_driver",
                  "AR.Drone 2.0 driver: /uav/cmd_vel -> AT*PCMD (30 ms), navdata -> /uav/drone_status.\n"
                  "/uav/flight_command: take-off, land, emergency, reset. Hovers when cmd_vel stops; lands\n"
                  "on request and on SIGINT/SIGTERM.");
  p.option("--host", "IPV4", "the drone's address (default 192.168.1.1, the drone's own Wi-Fi)", &host);
  p.option("--at-port", "PORT", "AT command port (default 5556)", &at_port);
  p.option("--navdata-port", "PORT", "navdata port (default 5554)", &nav_port);
  p.option("--cmd-timeout", "SECONDS", "hover when cmd_vel is older (default 0.3)", &cmd_timeout);
  p.option("--navdata-timeout", "SECONDS", "DEVICE_LOST after this long without navdata (default 1)", &nav_timeout);
  p.flag("--takeoff", "take off on start (default: stay landed until a TAKEOFF flight command)", &takeoff);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("ardrone_driver", [&] {
    const sockaddr_in at_addr = pr::UdpSocket::address(host, static_cast<uint16_t>(at_port));
    const sockaddr_in nav_addr = pr::UdpSocket::address(host, static_cast<uint16_t>(nav_port));
    pr::UdpSocket at("0.0.0.0", 0), nav("0.0.0.0", 0);
    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::DroneStatus> status_pub(node, bd::topics::kDroneStatus);
    drv::DeviceWarnings warn(node, "ardrone_driver");
    std::mutex m;
    geometry_msgs::msg::Twist cmd;
    double cmd_t = -1e9;
    bd::Subscriber<geometry_msgs::msg::Twist> cmd_sub(node, bd::topics::kCmdVel,
                                                      [&](const geometry_msgs::msg::Twist& t) {
                                                        std::lock_guard<std::mutex> l(m);
                                                        cmd = t;
                                                        cmd_t = app::mono_now();
                                                      });
    // What the drone is meant to do, tracked against its navdata (ArdroneFlight: take-off and
    // land as levels every cycle, the emergency edge only where it applies, FTRIM, CTRL ack).
    pr::ArdroneFlight flight;
    if (takeoff) flight.request(pr::ArdroneFlight::Request::Takeoff);
    unsigned long refused = 0;
    bd::Subscriber<bilateral_msgs::msg::FlightCommand> fc_sub(
        node, bd::topics::kFlightCommand, [&](const bilateral_msgs::msg::FlightCommand& c) {
          std::lock_guard<std::mutex> l(m);
          const std::string who = c.source().empty() ? "an unnamed source" : c.source();
          using R = pr::ArdroneFlight::Request;
          std::string why;
          switch (c.command()) {
            case FC::TAKEOFF:
              why = flight.request(R::Takeoff);
              if (why.empty()) LOG_INFO("take-off requested by " << who);
              break;
            case FC::LAND:
              why = flight.request(R::Land);
              if (why.empty()) LOG_INFO("land requested by " << who);
              break;
            case FC::EMERGENCY:
              why = flight.request(R::Emergency);
              if (why.empty()) LOG_WARN("EMERGENCY (motors off) requested by " << who);
              break;
            case FC::RESET_EMERGENCY:
              why = flight.request(R::ResetEmergency);
              if (why.empty()) LOG_INFO("emergency reset requested by " << who);
              break;
            default:
              why = "unknown flight command " + std::to_string(int(c.command())) + " (1..4 expected)";
          }
          if (!why.empty()) {
            ++refused;
            LOG_WARN("refused flight command " << int(c.command()) << " from " << who << ": " << why);
            warn.publish(app::make_warning(WC::UNSAFE_VALUE_REFUSED, WC::SEVERITY_WARNING, true, {0, 0},
                                           "ardrone_driver", "refused flight command from " + who + ": " + why));
          }
        });
    uint32_t seq = 0;
    auto send = [&](const std::string& s) { at.send_to(at_addr, s.data(), s.size()); };
    const uint8_t trigger[4] = {1, 0, 0, 0};
    nav.send_to(nav_addr, trigger, 4);
    send(pr::at_config(++seq, "general:navdata_demo", "TRUE"));
    send(pr::at_ref(++seq, pr::kRefBase));
    double last_trigger = app::mono_now(), last_wdg = last_trigger;
    bilateral::core::StreamWatchdog nav_watch(nav_timeout, last_trigger);  // armed: a drone that never answers
    uint32_t nav_errors = 0;
    pr::SequenceFilter nav_order;
    app::run_periodic(std::chrono::milliseconds(30), [&] {
      const double t = app::mono_now();
      {
        std::lock_guard<std::mutex> l(m);
        const pr::ArdroneFlight::Cycle c = flight.cycle(seq);
        send(c.commands);
        const bool fresh = c.pcmd_allowed && t - cmd_t <= cmd_timeout;
        send(fresh ? pr::at_pcmd(++seq, cmd.linear().x(), cmd.linear().y(), cmd.linear().z(), cmd.angular().z())
                   : pr::at_pcmd(++seq, 0, 0, 0, 0));  // stale cmd_vel or not meant to fly: hover
      }
      if (t - last_wdg >= 1.0) {  // reset the drone's communication watchdog
        last_wdg = t;
        send(pr::at_comwdg(++seq));
      }
      uint8_t buf[4096];
      long n;
      while ((n = nav.receive(buf, sizeof buf, 0)) >= 0) {
        std::string why;
        const auto d = pr::parse_navdata(buf, static_cast<std::size_t>(std::min<long>(n, sizeof buf)), &why);
        if (!d || !d->has_demo) {
          ++nav_errors;
          const std::string reason = d ? std::string("no demo option") : why;
          if (warn.fault(DeviceFault::MalformedData, t, "malformed navdata dropped: " + reason))
            LOG_WARN("dropped navdata (" << reason << "); " << nav_errors << " so far");
          continue;
        }
        if (nav_order.check(d->sequence) == pr::SequenceFilter::Verdict::Stale) {
          if (nav_order.stale() <= 10 || nav_order.stale() % 100 == 0)
            LOG_WARN("dropped out-of-order navdata " << d->sequence << " (after " << nav_order.last() << "); "
                                                     << nav_order.stale() << " so far");
          continue;
        }
        if (nav_watch.feed(t) == bilateral::core::StreamWatchdog::Edge::Back)
          warn.cleared(DeviceFault::NoData, "navdata from the AR.Drone again");
        bilateral_msgs::msg::DroneStatus s;
        s.header(app::header("base_link"));
        s.state(static_cast<uint8_t>(d->ctrl_state >> 16));
        {
          std::lock_guard<std::mutex> l(m);
          const bool was_emergency = flight.in_emergency();
          flight.on_navdata(d->state, d->ctrl_state >> 16);
          if (flight.in_emergency() && !was_emergency)
            warn.fault(DeviceFault::DeviceEmergency, t, "the AR.Drone reports emergency (motors off)");
          else if (!flight.in_emergency() && was_emergency)
            warn.cleared(DeviceFault::DeviceEmergency, "the AR.Drone's emergency is cleared");
        }
        s.connected(true);
        s.emergency((d->state & (1u << 31)) != 0);
        s.battery_percent(static_cast<float>(d->battery_percent));
        s.roll_deg(d->phi_mdeg / 1000.0f);
        s.pitch_deg(d->theta_mdeg / 1000.0f);
        s.yaw_deg(d->psi_mdeg / 1000.0f);
        s.altitude_m(d->altitude_mm / 1000.0f);
        s.vx_m_s(d->vx_mm_s / 1000.0f);
        s.vy_m_s(d->vy_mm_s / 1000.0f);
        s.navdata_sequence(d->sequence);
        s.navdata_errors(nav_errors);
        status_pub.publish(s);
      }
      if (!nav_watch.fresh(t)) {
        if (nav_watch.check(t) == bilateral::core::StreamWatchdog::Edge::Lost) {
          nav_order.forget();  // it may come back counting from anywhere
          {
            std::lock_guard<std::mutex> l(m);
            flight.on_connection_lost();  // no take-off after it returns without a new request
          }
          LOG_WARN("no navdata from " << host << " for " << nav_timeout << " s");
          warn.fault(DeviceFault::NoData, t, "no navdata from the AR.Drone at " + host);
        }
        if (t - last_trigger > 1.0) {  // ask again: the drone may have rebooted
          last_trigger = t;
          nav.send_to(nav_addr, trigger, 4);
          send(pr::at_config(++seq, "general:navdata_demo", "TRUE"));
        }
      }
    });
    for (int k = 0; k < 10; ++k) send(pr::at_ref(++seq, pr::kRefBase));  // land (repeated: UDP may drop one)
    node.set_exit_stat("device", "{\"malformed\":" + std::to_string(nav_errors) +
                                     ",\"out_of_order\":" + std::to_string(nav_order.stale()) +
                                     ",\"refused_commands\":" + std::to_string(refused) + "}");
    LOG_INFO("landing sent; " << nav_errors << " malformed and " << nav_order.stale()
                              << " out-of-order navdata datagram(s) dropped; " << refused
                              << " flight command(s) refused");
    return 0;
  });
}
