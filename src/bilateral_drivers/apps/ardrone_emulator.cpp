// ardrone_emulator: an AR.Drone 2.0 on loopback (its protocol side from bilateral_device_emulation,
// written from the SDK guide, not from the driver's codec). AT commands in on UDP (default 5556) move the
// core quadrotor model (REF take-off/land/emergency, PCMD tilt/climb/yaw, hover on flag 0 or
// after 2 s without commands); navdata out on UDP (default 5554) in demo mode at 15 Hz to
// whoever sent the navdata trigger. --garbage N makes every Nth navdata datagram corrupt.
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include <arpa/inet.h>

#include <memory>

#include "bilateral_device_emulation/ardrone_device.hpp"
#include "bilateral_device_emulation/natnet_server.hpp"
#include "bilateral_protocols/ardrone.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/udp.hpp"

namespace pr = bilateral::protocols;
namespace dev = bilateral::device_side;
namespace core = bilateral::core;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1";
  int at_port = pr::kArdroneAtPort, nav_port = pr::kArdroneNavdataPort, garbage = 0, stale_every = 0;
  bilateral::dds::ArgParser p(
      "ardrone_emulator",
      "AR.Drone 2.0 emulator: AT commands (UDP) drive the core quadrotor model; navdata (UDP) back.");
  p.option("--bind", "IPV4", "address to listen on (default 127.0.0.1)", &bind);
  p.option("--at-port", "PORT", "AT command port (default 5556)", &at_port);
  p.option("--navdata-port", "PORT", "navdata port (default 5554)", &nav_port);
  p.option("--garbage", "N", "every Nth navdata datagram is corrupt (default 0: never)", &garbage);
  p.option("--stale-every", "N", "after every Nth navdata datagram, send the previous one again (default 0: never)",
           &stale_every);
  // The flight-lab mode: the same model also streams itself as an OptiTrack rigid body, so the
  // whole driver chain (ardrone_driver, optitrack_driver) can fly against one emulated drone.
  int natnet_cmd = 0, natnet_data = pr::kNatNetDataPort;
  double start_x = 0, start_y = 0;
  p.option("--natnet-command-port", "PORT", "also serve NatNet (OptiTrack) on this command port (default: off)",
           &natnet_cmd);
  p.option("--natnet-data-port", "PORT", "the NatNet client's data port (default 1511)", &natnet_data);
  std::string scenario_file = bilateral::app::default_scenario(),
              sim_config = bilateral::app::default_config("uav_sim");
  std::string disturbance;
  int seed = 1;
  bool start_given = false, no_room = false;
  p.flag("--no-room", "fly in an open space without walls (protocol tests; the model still has uav_sim's disturbance)",
         &no_room);
  p.option("--scenario", "FILE",
           "the room: the model crashes into its walls as uav_sim's does, and the drone stands "
           "at its start (default " +
               scenario_file + ")",
           &scenario_file);
  p.option("--config", "FILE", "the model's parameters and disturbance, as uav_sim (default " + sim_config + ")",
           &sim_config);
  p.option("--disturbance", "X", "disturbance intensity, overrides the config's (0..100)", &disturbance);
  p.option("--seed", "N", "seed of the disturbance (default 1)", &seed);
  p.option("--start-x", "M", "where the drone stands at start (default: the scenario's start)", &start_x);
  p.option("--start-y", "M", "", &start_y);
  p.parse(argc, argv);
  for (int k = 1; k < argc; ++k) start_given |= std::string(argv[k]).rfind("--start-", 0) == 0;
  bilateral::dds::install_shutdown_handlers();
  try {
    // The same room, model and disturbance as uav_sim: a contact is a crash (emergency, motors
    // off) and the mocap stream shows the drone where it hit the wall.
    const bilateral::app::Scenario sc = bilateral::app::load_scenario(scenario_file);
    bilateral::app::SimConfig sim = bilateral::app::sim_config(bilateral::io::YamlDoc::load(sim_config), sc);
    if (!disturbance.empty()) sim.model.disturbance_intensity = bilateral::app::parse_disturbance(disturbance);
    if (!start_given && !no_room) {
      start_x = sc.start.x();
      start_y = sc.start.y();
    }
    pr::UdpSocket at(bind, static_cast<uint16_t>(at_port)), nav(bind, static_cast<uint16_t>(nav_port));
    core::QuadrotorModel model(sim.model, static_cast<uint64_t>(seed) * 7919 + 17);
    model.reset({start_x, start_y, 0});
    std::unique_ptr<pr::UdpSocket> natnet;
    if (natnet_cmd > 0) natnet = std::make_unique<pr::UdpSocket>(bind, static_cast<uint16_t>(natnet_cmd));
    bool natnet_client = false;
    sockaddr_in natnet_to{};
    int32_t natnet_frame = 0;
    auto next_mocap = Clock::now();
    enum { Landed = 2, Flying = 3, Hovering = 4, TakingOff = 6, Landing = 8 } state = Landed;
    bool emergency = false, have_client = false, last_bit8 = false, command_ack = false;
    unsigned long ftrims = 0;
    double motors_cut_steady_s = -1;  // the first emergency edge, on the host's monotonic clock
    sockaddr_in client{};
    core::TwistCommand cmd;
    auto last_at = Clock::now(), next_nav = Clock::now(), next_step = Clock::now();
    uint32_t seq = 0, last_seq = 0;
    unsigned long bad_at = 0;
    std::vector<uint8_t> previous_nav;
    double battery = 100;
    std::fprintf(stderr, "ardrone_emulator: AT on %s:%d, navdata on %s:%d; room '%s', disturbance x%.2f\n",
                 bind.c_str(), at_port, bind.c_str(), nav_port, no_room ? "none (open space)" : sc.name.c_str(),
                 sim.model.disturbance_intensity);
    while (!bilateral::dds::shutdown_requested()) {
      uint8_t buf[1024];
      long n;
      while ((n = at.receive(buf, sizeof buf, 0)) >= 0) {
        std::size_t errors = 0;
        for (const auto& c :
             dev::read_at_commands(buf, static_cast<std::size_t>(std::min<long>(n, sizeof buf)), &errors)) {
          if (c.seq != 1 && c.seq <= last_seq) continue;  // the drone ignores old sequence numbers (1 resets)
          last_seq = c.seq;
          last_at = Clock::now();
          if (c.name == "REF" && !c.args.empty()) {
            const unsigned long bits = std::strtoul(c.args[0].c_str(), nullptr, 10);
            // The emergency bit acts on its rising edge: it cuts the motors of a drone that
            // is not in emergency and clears the emergency of one that is (the SDK's reset).
            const bool bit8 = (bits & (1u << 8)) != 0, edge = bit8 && !last_bit8;
            last_bit8 = bit8;
            if (edge) {
              emergency = !emergency;
              if (emergency) {  // motors off: it drops where it is
                if (motors_cut_steady_s < 0)
                  motors_cut_steady_s =
                      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
                state = Landed;
                model.reset({model.state().position.x(), model.state().position.y(), 0}, model.state().yaw);
              }
              std::fprintf(stderr, emergency ? "ardrone_emulator: emergency\n" : "ardrone_emulator: emergency reset\n");
            } else if (bit8) {
              // held: no further effect
            } else if ((bits & (1u << 9)) && state == Landed && !emergency) {
              state = TakingOff;
              std::fprintf(stderr, "ardrone_emulator: taking off\n");
            } else if (!(bits & (1u << 9)) && (state == Flying || state == Hovering || state == TakingOff)) {
              state = Landing;
              std::fprintf(stderr, "ardrone_emulator: landing\n");
            }
          } else if (c.name == "CONFIG") {
            command_ack = true;  // navdata bit 6 until the client sends AT*CTRL=seq,5,0 (SDK)
          } else if (c.name == "CTRL" && !c.args.empty() && c.args[0] == "5") {
            command_ack = false;
          } else if (c.name == "FTRIM") {
            if (state == Landed) ++ftrims;
          } else if (c.name == "PCMD" && c.args.size() == 5) {
            const bool progressive = c.args[0] == "1";
            auto f = [&](int k) { return dev::at_float_argument(c.args[static_cast<std::size_t>(k)]); };
            cmd = progressive ? core::TwistCommand{-f(2), -f(1), f(3), -f(4)} : core::TwistCommand{};
          }
        }
        bad_at += errors;
      }
      if ((n = nav.receive(buf, sizeof buf, 0, &client)) >= 0) have_client = true;  // the navdata trigger
      const auto now = Clock::now();
      if (now >= next_step) {  // 200 Hz physics
        next_step += std::chrono::milliseconds(5);
        core::TwistCommand c = (now - last_at > std::chrono::seconds(2)) ? core::TwistCommand{} : cmd;
        if (state == TakingOff) c = core::TwistCommand{0, 0, 1, 0};
        if (state == Landing) c = core::TwistCommand{0, 0, -1, 0};
        if (state == Landed || emergency) c = core::TwistCommand{};
        if (state != Landed && !emergency) model.step(c, 0.005, no_room ? nullptr : &sc.map);
        if (model.crashed() && !emergency) {  // the propellers hit the wall: the drone's own emergency
          emergency = true;
          state = Landed;
          std::fprintf(stderr, "ardrone_emulator: crash at (%.2f, %.2f) at %.2f m/s: emergency, motors off\n",
                       model.impact_position().x(), model.impact_position().y(), model.impact_speed());
          model.reset({model.impact_position().x(), model.impact_position().y(), 0}, model.state().yaw);
        }
        const double z = model.state().position.z();
        if (state == TakingOff && z >= 0.9) state = Hovering;
        if (state == Landing && z <= 0.02) {  // on the ground: standing still
          state = Landed;
          model.reset({model.state().position.x(), model.state().position.y(), 0}, model.state().yaw);
        }
        if (state == Hovering && !c.is_hover()) state = Flying;
        if (state == Flying && c.is_hover()) state = Hovering;
        battery = std::max(0.0, battery - (state == Landed ? 0.0 : 0.005 * 0.005));
      }
      if (natnet) {  // OptiTrack at 120 Hz: the model's pose as rigid body 1
        sockaddr_in from{};
        if (natnet->receive(buf, sizeof buf, 0, &from) >= 4 &&
            dev::natnet_is_message(buf, sizeof buf, 0)) {  // NAT_CONNECT
          const auto info = dev::natnet_server_info("Motive (bilateral flight lab)", 3, 0);
          natnet->send_to(from, info.data(), info.size());
          natnet_to = from;
          natnet_to.sin_port = htons(static_cast<uint16_t>(natnet_data));
          natnet_client = true;
        }
        if (natnet_client && now >= next_mocap) {
          next_mocap += std::chrono::microseconds(8333);
          const auto& s = model.state();
          dev::MocapFrame f;
          f.number = ++natnet_frame;
          f.timestamp_s = natnet_frame / 120.0;
          dev::MocapRigidBody b;
          b.id = 1;
          b.x = static_cast<float>(s.position.x());
          b.y = static_cast<float>(s.position.y());
          b.z = static_cast<float>(s.position.z());
          b.qz = static_cast<float>(std::sin(0.5 * s.yaw));
          b.qw = static_cast<float>(std::cos(0.5 * s.yaw));
          f.bodies.push_back(b);
          const auto bytes = dev::natnet_frame(f, 3, 0);
          natnet->send_to(natnet_to, bytes.data(), bytes.size());
        }
      }
      if (have_client && now >= next_nav) {  // 15 Hz navdata, demo mode
        next_nav += std::chrono::microseconds(66667);
        const auto& s = model.state();
        const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
        dev::DroneTelemetry d;
        d.state_bits = (state == Landed ? 0u : 1u) | (command_ack ? (1u << 6) : 0u) | (emergency ? (1u << 31) : 0u);
        d.sequence = ++seq;
        d.control_state = static_cast<uint32_t>(emergency ? 0 : state);
        d.battery_percent = static_cast<uint32_t>(battery);
        d.pitch_mdeg = static_cast<float>(-model.pitch() * 180.0 / M_PI * 1000.0);  // nose down < 0
        d.roll_mdeg = static_cast<float>(-model.roll() * 180.0 / M_PI * 1000.0);
        d.yaw_mdeg = static_cast<float>(s.yaw * 180.0 / M_PI * 1000.0);
        d.altitude_mm = static_cast<int32_t>(s.position.z() * 1000);
        d.vx_mm_s = static_cast<float>((c * s.velocity.x() + sn * s.velocity.y()) * 1000);
        d.vy_mm_s = static_cast<float>((-sn * s.velocity.x() + c * s.velocity.y()) * 1000);
        d.vz_mm_s = static_cast<float>(s.velocity.z() * 1000);
        auto bytes = dev::navdata_datagram(d);
        if (garbage > 0 && seq % static_cast<uint32_t>(garbage) == 0) bytes[20] ^= 0x5A;
        nav.send_to(client, bytes.data(), bytes.size());
        if (stale_every > 0 && seq % static_cast<uint32_t>(stale_every) == 0 && !previous_nav.empty())
          nav.send_to(client, previous_nav.data(), previous_nav.size());
        previous_nav = bytes;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::fprintf(stderr,
                 "ardrone_emulator: %lu malformed AT command(s), %lu flat trim(s) on the ground, command ack %s\n",
                 bad_at, ftrims, command_ack ? "still pending" : "clear");
    // The same as one JSON line on stdout, for tests: motors_cut_steady_s is when a REF's
    // emergency edge first cut the motors (CLOCK_MONOTONIC seconds, comparable across the
    // processes of one host; -1: never).
    std::printf("{\"malformed_at\":%lu,\"flat_trims\":%lu,\"motors_cut_steady_s\":%.6f}\n", bad_at, ftrims,
                motors_cut_steady_s);
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ardrone_emulator: error: %s\n", e.what());
    return 2;
  }
}
