// myo_emulator: a Myo streamer (thesis appendix D protocol, from bilateral_device_emulation, not
// from the driver's codec) whose pose and arm roll follow a script, for tests and the
// emulated-hardware mode.
//   --script "0:rest:9,2:fist:9,2.5:fist:11,3:notOnArm:9"   (seconds:pose:roll, from the start)
// Faults to try a client with: --garbage N (every Nth reply malformed), --stray N (N unsolicited
// replies at the first request), --late-every N --late-ms MS (every Nth reply MS late).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <sstream>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_device_emulation/myo_streamer_device.hpp"
#include "bilateral_protocols/udp.hpp"

namespace dev = bilateral::device_side;
using bilateral::protocols::UdpSocket;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string bind = "127.0.0.1", script = "0:rest:9";
  int port = 5000, garbage = 0, stray = 0, late_every = 0;
  double late_ms = 300;
  bilateral::dds::ArgParser p("myo_emulator", "Myo streamer emulator: answers GET DATA with scripted poses and roll.");
  p.option("--bind", "IPV4", "address to listen on (default 127.0.0.1)", &bind);
  p.option("--port", "PORT", "UDP port (default 5000)", &port);
  p.option("--script", "T:POSE:ROLL,...",
           "pose/roll changes at T seconds (default 0:rest:9); POSE: rest fist waveIn waveOut fingersSpread\n"
           "doubleTap unknown notOnArm",
           &script);
  p.option("--garbage", "N", "every Nth reply is malformed (default 0: never)", &garbage);
  p.option("--stray", "N", "send N unsolicited replies when the first request arrives (default 0)", &stray);
  p.option("--late-every", "N", "every Nth reply is sent --late-ms late (default 0: never)", &late_every);
  p.option("--late-ms", "MS", "delay of a late reply (default 300)", &late_ms);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  struct Step {
    double t;
    dev::MyoReading r;
  };
  std::vector<Step> steps;
  std::stringstream ss(script);
  std::string item;
  const std::vector<std::string> poses = {"rest", "fist", "waveIn", "waveOut", "fingersSpread", "doubleTap", "unknown"};
  while (std::getline(ss, item, ',')) {
    char pose[32];
    double t;
    int roll;
    if (std::sscanf(item.c_str(), "%lf:%31[a-zA-Z]:%d", &t, pose, &roll) != 3 || roll < 0 || roll > 18) {
      std::fprintf(stderr, "myo_emulator: error: bad script step '%s' (T:POSE:ROLL, roll 0..18)\n", item.c_str());
      return 2;
    }
    dev::MyoReading r;
    r.roll = roll;
    if (std::string(pose) == "notOnArm") {
      r.pose = "Not on arm";
      r.arm = "None";
    } else if (std::find(poses.begin(), poses.end(), pose) != poses.end()) {
      r.pose = pose;
    } else {
      std::fprintf(stderr, "myo_emulator: error: unknown pose '%s'\n", pose);
      return 2;
    }
    steps.push_back({t, r});
  }
  try {
    UdpSocket sock(bind, static_cast<uint16_t>(port));
    std::fprintf(stderr, "myo_emulator: listening on %s:%d\n", bind.c_str(), port);
    const auto start = Clock::now();
    unsigned long replies = 0, ignored = 0;
    struct Due {
      Clock::time_point when;
      sockaddr_in to;
      std::vector<uint8_t> bytes;
    };
    std::deque<Due> late;
    bool strays_sent = false;
    while (!bilateral::dds::shutdown_requested()) {
      while (!late.empty() && late.front().when <= Clock::now()) {
        sock.send_to(late.front().to, late.front().bytes.data(), late.front().bytes.size());
        late.pop_front();
      }
      uint8_t buf[64];
      sockaddr_in from{};
      const long n = sock.receive(buf, sizeof buf, 5, &from);
      if (n < 0) continue;
      if (!dev::is_get_data(buf, static_cast<std::size_t>(n))) {
        ++ignored;
        continue;
      }
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      dev::MyoReading r = steps.front().r;
      for (const auto& st : steps)
        if (st.t <= t) r = st.r;
      if (!strays_sent) {
        strays_sent = true;
        dev::MyoReading old = r;
        old.pose = "waveOut";  // stale: not what the arm does now
        for (int k = 0; k < stray; ++k) {
          const auto bytes = dev::myo_streamer_reply(old);
          sock.send_to(from, bytes.data(), bytes.size());
        }
      }
      ++replies;
      if (garbage > 0 && replies % static_cast<unsigned long>(garbage) == 0) {
        const char junk[] = "fist ; Right Arm ; Unlocked ; 99";  // short and out of range
        sock.send_to(from, junk, sizeof junk);
        continue;
      }
      const auto bytes = dev::myo_streamer_reply(r);
      if (late_every > 0 && replies % static_cast<unsigned long>(late_every) == 0) {
        late.push_back({Clock::now() + std::chrono::microseconds(static_cast<int64_t>(late_ms * 1000)), from, bytes});
        continue;
      }
      sock.send_to(from, bytes.data(), bytes.size());
    }
    std::fprintf(stderr, "myo_emulator: %lu replies, %lu other datagrams ignored\n", replies, ignored);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "myo_emulator: error: %s\n", e.what());
    return 2;
  }
}
