// optitrack_emulator: a NatNet server (unicast) built on bilateral_device_emulation (written
// from the NatNet SDK's packet description, not from the driver's codec): answers NAT_CONNECT
// with the server info and streams frames of data with one rigid body flying a circle (--radius,
// --period, centred at --centre-x/--centre-y, 1 m high, heading along the circle) or hovering
// (--radius 0). Faults and modes to try a client with: other stream versions, Y-up, frames sent
// to the CONNECT's address, bursts, a silent server, an absent body, a unicast subscription that
// expires without keep-alives, frames that reach a client before any server info (as a
// multicast server streams to everyone, asked or not).
#include <arpa/inet.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_device_emulation/natnet_server.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

namespace dev = bilateral::device_side;
using bilateral::protocols::UdpSocket;

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1", up_axis = "z", stream_to = "data";
  int command_port = 1510, data_port = 1511, body = 1, major = 3, minor = 0;
  int untracked_every = 0, drop_every = 0, stale_every = 0, burst = 1;
  double rate = 120, radius = 1.0, period = 10.0, cx = 2.5, cy = 3.0, expire = 0;
  bool no_stream = false, unasked = false;
  bilateral::dds::ArgParser p("optitrack_emulator", "NatNet server emulator: one rigid body on a circle.");
  p.option("--bind", "IPV4", "address of the command port (default 127.0.0.1)", &bind);
  p.option("--command-port", "PORT", "command port (default 1510)", &command_port);
  p.option("--data-port", "PORT", "the client's data port (default 1511)", &data_port);
  p.option("--natnet-major", "N", "stream version major (default 3)", &major);
  p.option("--natnet-minor", "N", "stream version minor (default 0)", &minor);
  p.option("--rigid-body", "ID", "its streaming ID (default 1)", &body);
  p.option("--rate", "HZ", "frame rate (default 120)", &rate);
  p.option("--radius", "M", "circle radius (default 1; 0 = hover)", &radius);
  p.option("--period", "SECONDS", "time per circle (default 10)", &period);
  p.option("--centre-x", "M", "(default 2.5)", &cx);
  p.option("--centre-y", "M", "(default 3.0)", &cy);
  p.option("--up-axis", "z|y", "stream Z-up (default) or Y-up as Motive does by default", &up_axis);
  p.option("--stream-to", "data|command",
           "send frames to the client's data port (default) or back to the address its CONNECT came from", &stream_to);
  p.option("--burst", "N", "send frames N at a time, back to back (their timestamps stay 1/rate apart)", &burst);
  p.option("--expire", "SECONDS",
           "stop streaming to a client silent (no CONNECT, no KEEPALIVE) this long (default 0: never)", &expire);
  p.flag("--no-stream", "answer CONNECT but never stream a frame", &no_stream);
  p.flag("--stream-unasked",
         "stream to --bind:--data-port from the start, before any CONNECT (as a multicast server\n"
         "streams to everyone): a client gets frames before the server info",
         &unasked);
  p.option("--untracked-every", "N", "every Nth frame marks the body untracked (default 0: never)", &untracked_every);
  p.option("--drop-every", "N", "skip every Nth frame number (default 0: never)", &drop_every);
  p.option("--stale-every", "N", "after every Nth frame, send the previous one again (default 0: never)", &stale_every);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  try {
    if (up_axis != "z" && up_axis != "y") throw bilateral::io::ConfigError("--up-axis", "", "must be z or y");
    if (stream_to != "data" && stream_to != "command")
      throw bilateral::io::ConfigError("--stream-to", "", "must be data or command");
    if (burst < 1) throw bilateral::io::ConfigError("--burst", "", "must be at least 1");
    if (unasked && stream_to == "command")
      throw bilateral::io::ConfigError("--stream-unasked", "",
                                       "streams to the data port: not with --stream-to command");
    UdpSocket cmd(bind, static_cast<uint16_t>(command_port)), out("0.0.0.0", 0);
    bool have_client = unasked, connected = false;
    sockaddr_in client = UdpSocket::address(bind, static_cast<uint16_t>(data_port)), client_cmd{};
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    double last_heard = 0;
    int32_t frame = 0;
    std::vector<uint8_t> previous;
    std::vector<std::vector<uint8_t>> pending;
    while (!bilateral::dds::shutdown_requested()) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      uint8_t buf[1024];
      sockaddr_in from{};
      long n;
      while ((n = cmd.receive(buf, sizeof buf, 0, &from)) >= 0) {
        const auto size = static_cast<std::size_t>(n);
        if (dev::natnet_is_message(buf, size, 0)) {  // NAT_CONNECT
          const auto info = dev::natnet_server_info("Motive (bilateral emulator)", static_cast<uint8_t>(major),
                                                    static_cast<uint8_t>(minor));
          cmd.send_to(from, info.data(), info.size());
          client_cmd = from;
          client = from;
          client.sin_port = htons(static_cast<uint16_t>(data_port));
          if (!connected) std::fprintf(stderr, "optitrack_emulator: client connected\n");
          connected = have_client = true;
          last_heard = t;
        } else if (dev::natnet_is_message(buf, size, 10)) {  // NAT_KEEPALIVE
          last_heard = t;
        }
      }
      const bool subscribed = have_client && (expire <= 0 || t - last_heard <= expire);
      if (subscribed && !no_stream) {
        ++frame;
        if (drop_every > 0 && frame % drop_every == 0) ++frame;  // a lost frame number
        dev::MocapFrame f;
        f.number = frame;
        f.timestamp_s = frame / rate;
        const double a = radius > 0 ? 2 * M_PI * f.timestamp_s / period : 0;
        dev::MocapRigidBody b;
        b.id = body;
        double x = cx + radius * std::cos(a), y = cy + radius * std::sin(a), z = 1.0;
        const double heading = a + M_PI / 2;  // along the circle
        double qx = 0, qy = 0, qz = std::sin(heading / 2), qw = std::cos(heading / 2);
        if (up_axis == "y") {  // Motive's Y-up: (x, y, z)_yup = (x, z, -y)_zup
          const double yy = y;
          y = z;
          z = -yy;
          const double qyy = qy;
          qy = qz;
          qz = -qyy;
        }
        b.x = static_cast<float>(x);
        b.y = static_cast<float>(y);
        b.z = static_cast<float>(z);
        b.qx = static_cast<float>(qx);
        b.qy = static_cast<float>(qy);
        b.qz = static_cast<float>(qz);
        b.qw = static_cast<float>(qw);
        b.tracked = !(untracked_every > 0 && frame % untracked_every == 0);
        b.markers = {b.x + 0.05f, b.y, b.z, b.x - 0.05f, b.y, b.z, b.x, b.y + 0.05f, b.z};
        f.bodies.push_back(b);
        f.unlabeled = {0.25f, -0.5f, 0.01f};  // a stray reflection on the floor
        const auto bytes = dev::natnet_frame(f, static_cast<uint8_t>(major), static_cast<uint8_t>(minor));
        pending.push_back(bytes);
        if (static_cast<int>(pending.size()) >= burst) {
          for (const auto& packet : pending) {
            if (stream_to == "command")
              cmd.send_to(client_cmd, packet.data(), packet.size());
            else
              out.send_to(client, packet.data(), packet.size());
          }
          pending.clear();
        }
        if (stale_every > 0 && frame % stale_every == 0 && !previous.empty())
          out.send_to(client, previous.data(), previous.size());  // late, out of order
        previous = bytes;
      }
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
      std::this_thread::sleep_until(next);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "optitrack_emulator: error: %s\n", e.what());
    return 2;
  }
}
