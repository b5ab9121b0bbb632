// optitrack_emulator: a NatNet server (unicast): answers NAT_CONNECT with the server info and
// streams frames of data to the client's data port, with one rigid body flying a circle
// (--radius, --period, centred at --centre-x/--centre-y, 1 m high) or hovering (--radius 0).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>
#include <thread>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/udp.hpp"

#include <arpa/inet.h>

namespace pr = bilateral::protocols;

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1";
  int command_port = pr::kNatNetCommandPort, data_port = pr::kNatNetDataPort, body = 1, major = 3, minor = 0;
  int untracked_every = 0, drop_every = 0, stale_every = 0;
  double rate = 120, radius = 1.0, period = 10.0, cx = 2.5, cy = 3.0;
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
  p.option("--untracked-every", "N", "every Nth frame marks the body untracked (default 0: never)", &untracked_every);
  p.option("--drop-every", "N", "skip every Nth frame number (default 0: never)", &drop_every);
  p.option("--stale-every", "N", "after every Nth frame, send the previous one again (default 0: never)", &stale_every);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  try {
    const pr::NatNetVersion v{static_cast<uint8_t>(major), static_cast<uint8_t>(minor)};
    pr::UdpSocket cmd(bind, static_cast<uint16_t>(command_port)), out("0.0.0.0", 0);
    bool have_client = false;
    sockaddr_in client{};
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    int32_t frame = 0;
    std::vector<uint8_t> previous;
    while (!bilateral::dds::shutdown_requested()) {
      uint8_t buf[1024];
      sockaddr_in from{};
      if (cmd.receive(buf, sizeof buf, 0, &from) >= 4 && (buf[0] | (buf[1] << 8)) == pr::kNatConnect) {
        const auto info = pr::encode_server_info("Motive (bilateral emulator)", v);
        cmd.send_to(from, info.data(), info.size());
        client = from;
        client.sin_port = htons(static_cast<uint16_t>(data_port));
        if (!have_client) std::fprintf(stderr, "optitrack_emulator: client connected\n");
        have_client = true;
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (have_client) {
        ++frame;
        if (drop_every > 0 && frame % drop_every == 0) ++frame;  // a lost frame number
        pr::NatNetFrame f;
        f.frame = frame;
        const double a = 2 * M_PI * t / period;
        pr::NatNetRigidBody b;
        b.id = body;
        b.x = static_cast<float>(cx + radius * std::cos(a));
        b.y = static_cast<float>(cy + radius * std::sin(a));
        b.z = 1.0f;
        b.tracking_valid = !(untracked_every > 0 && frame % untracked_every == 0);
        f.bodies.push_back(b);
        const auto bytes = pr::encode_frame(f, v);
        out.send_to(client, bytes.data(), bytes.size());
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
