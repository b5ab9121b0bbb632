// myo_emulator: a Myo streamer (thesis appendix D protocol) whose pose and arm roll follow a
// script, for tests and the emulated-hardware mode.
//   --script "0:rest:9,2:fist:9,2.5:fist:11,3:rest:11"   (seconds:pose:roll, from the start)
// --garbage N answers every Nth request with a malformed datagram (to exercise the driver).
#include <chrono>
#include <cstdio>
#include <sstream>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_protocols/myo_streamer.hpp"
#include "bilateral_protocols/udp.hpp"

namespace pr = bilateral::protocols;

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1", script = "0:rest:9";
  int port = pr::kMyoDefaultPort, garbage = 0;
  bilateral::dds::ArgParser p("myo_emulator", "Myo streamer emulator: answers GET DATA with scripted poses and roll.");
  p.option("--bind", "IPV4", "address to listen on (default 127.0.0.1)", &bind);
  p.option("--port", "PORT", "UDP port (default 5000)", &port);
  p.option("--script", "T:POSE:ROLL,...", "pose/roll changes at T seconds (default 0:rest:9)", &script);
  p.option("--garbage", "N", "every Nth reply is malformed (default 0: never)", &garbage);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  struct Step {
    double t;
    pr::MyoSample s;
  };
  std::vector<Step> steps;
  std::stringstream ss(script);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char pose[32];
    double t;
    int roll;
    if (std::sscanf(item.c_str(), "%lf:%31[a-zA-Z]:%d", &t, pose, &roll) != 3 || roll < 0 || roll > 18) {
      std::fprintf(stderr, "myo_emulator: error: bad script step '%s' (T:POSE:ROLL, roll 0..18)\n", item.c_str());
      return 2;
    }
    // Reuse the codec's names: encode a known pose, parse it back.
    pr::MyoSample s;
    s.on_arm = true;
    s.arm = 1;
    s.unlocked = true;
    s.roll = static_cast<uint8_t>(roll);
    s.pitch = s.yaw = 9;
    bool found = false;
    for (uint8_t code : {0, 1, 2, 3, 4, 5}) {
      s.pose = code;
      const auto bytes = pr::encode_myo_reply(s);
      if (std::string(reinterpret_cast<const char*>(bytes.data())).rfind(std::string(pose) + " ;", 0) == 0) {
        found = true;
        break;
      }
    }
    if (!found) {
      std::fprintf(stderr, "myo_emulator: error: unknown pose '%s'\n", pose);
      return 2;
    }
    steps.push_back({t, s});
  }
  try {
    pr::UdpSocket sock(bind, static_cast<uint16_t>(port));
    std::fprintf(stderr, "myo_emulator: listening on %s:%d\n", bind.c_str(), port);
    const auto start = std::chrono::steady_clock::now();
    unsigned long replies = 0, ignored = 0;
    while (!bilateral::dds::shutdown_requested()) {
      uint8_t buf[64];
      sockaddr_in from{};
      const long n = sock.receive(buf, sizeof buf, 100, &from);
      if (n < 0) continue;
      if (!pr::is_myo_request(buf, static_cast<std::size_t>(n))) {
        ++ignored;
        continue;
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      pr::MyoSample s = steps.front().s;
      for (const auto& st : steps)
        if (st.t <= t) s = st.s;
      ++replies;
      if (garbage > 0 && replies % static_cast<unsigned long>(garbage) == 0) {
        const char junk[] = "fist ; Right Arm ; Unlocked ; 99";  // short and out of range
        sock.send_to(from, junk, sizeof junk);
        continue;
      }
      const auto bytes = pr::encode_myo_reply(s);
      sock.send_to(from, bytes.data(), bytes.size());
    }
    std::fprintf(stderr, "myo_emulator: %lu replies, %lu other datagrams ignored\n", replies, ignored);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "myo_emulator: error: %s\n", e.what());
    return 2;
  }
}
