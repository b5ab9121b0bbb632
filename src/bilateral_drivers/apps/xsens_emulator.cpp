// xsens_emulator: an MVN network streamer (bilateral_device_emulation, from the MVN streaming
// protocol specification, not from the driver's codec) sending the 23-segment model at 100 Hz,
// with the right hand moving from --from to --to over --move seconds (then resting there), in
// any pose type (--type 1 Euler/Y-up, 2 quaternion, 3 point positions/Y-up), split over
// datagrams of at most --max-datagram bytes, with props and finger segments, other characters,
// meta-data and time-code datagrams interleaved. --garbage N makes every Nth datagram
// malformed; --stale-every N re-sends the previous sample after every Nth (late, out of order).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_device_emulation/mvn_streamer.hpp"
#include "bilateral_protocols/udp.hpp"
#include "bilateral_io/config_error.hpp"

namespace dev = bilateral::device_side;
using bilateral::protocols::UdpSocket;

int main(int argc, char** argv) {
  std::string host = "127.0.0.1";
  int port = 9763, garbage = 0, stale_every = 0, type = 2, character = 0, characters = 1, props = 0;
  int max_datagram = 1500;
  double fx = 0, fy = 0, tx = 1, ty = 1, move = 2.0, rate = 100, yaw_deg = 30;
  bool fingers = false, extras = false;
  bilateral::dds::ArgParser p("xsens_emulator", "MVN network streamer emulator: a right hand moving along a line.");
  p.option("--host", "IPV4", "where to send (default 127.0.0.1)", &host);
  p.option("--port", "PORT", "UDP port (default 9763)", &port);
  p.option("--from-x", "M", "start of the hand (default 0)", &fx);
  p.option("--from-y", "M", "", &fy);
  p.option("--to-x", "M", "end of the hand (default 1)", &tx);
  p.option("--to-y", "M", "", &ty);
  p.option("--move", "SECONDS", "duration of the movement (default 2)", &move);
  p.option("--rate", "HZ", "samples per second (default 100)", &rate);
  p.option("--type", "1|2|3", "pose datagram type (default 2: quaternion)", &type);
  p.option("--hand-yaw", "DEG", "the hand's heading about the up axis (default 30)", &yaw_deg);
  p.option("--character", "ID", "character ID of the moving operator (default 0)", &character);
  p.option("--characters", "N", "characters streamed on the port; the others stand still (default 1)", &characters);
  p.option("--props", "N", "prop segments 24.. (0-4, default 0)", &props);
  p.flag("--fingers", "add the 40 finger-tracking segments", &fingers);
  p.option("--max-datagram", "BYTES", "split samples above this size (default 1500; 65507 = never)", &max_datagram);
  p.flag("--extras", "interleave meta-data (12) and time-code (25) datagrams every 10th sample", &extras);
  p.option("--garbage", "N", "every Nth datagram is malformed (default 0: never)", &garbage);
  p.option("--stale-every", "N", "after every Nth sample, send the previous one again (default 0: never)",
           &stale_every);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  try {
    if (props < 0 || props > 4) throw bilateral::io::ConfigError("--props", "", "must be 0..4");
    if (characters < 1 || characters > 8) throw bilateral::io::ConfigError("--characters", "", "must be 1..8");
    UdpSocket sock("0.0.0.0", 0);
    const sockaddr_in to = UdpSocket::address(host, static_cast<uint16_t>(port));
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    uint32_t sample = 0;
    unsigned long datagrams = 0;
    std::vector<std::vector<uint8_t>> previous;
    auto send = [&](std::vector<uint8_t> bytes) {
      ++datagrams;
      if (garbage > 0 && datagrams % static_cast<unsigned long>(garbage) == 0) bytes.resize(bytes.size() - 5);
      sock.send_to(to, bytes.data(), bytes.size());
    };
    while (!bilateral::dds::shutdown_requested()) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double a = move > 0 ? std::min(1.0, t / move) : 1.0;
      const uint32_t time_ms = static_cast<uint32_t>(t * 1000);
      ++sample;
      for (int ch = 0; ch < characters; ++ch) {
        const bool mover = ch == character || characters == 1;
        // The right hand (segment ID 11) where the pointing puts it, the person standing by it
        // (the other characters elsewhere), props and fingers at the person.
        const double hx = mover ? fx + a * (tx - fx) : 5.0 + ch, hy = mover ? fy + a * (ty - fy) : -1.0;
        std::vector<dev::MvnSegmentPose> segs = dev::standing_person(hx, hy + 0.25);
        const int count = 23 + props + (fingers ? 40 : 0);
        for (int k = 23; k < count; ++k) {
          dev::MvnSegmentPose s;
          s.segment_id = k < 23 + props ? 24 + (k - 23) : 24 + props + (k - 23 - props);
          s.x = hx;
          s.y = hy;
          s.z = 1.0;
          segs.push_back(s);
        }
        dev::MvnSegmentPose& hand = segs[10];
        hand.x = hx;
        hand.y = hy;
        hand.z = 1.2;
        hand.qw = std::cos(yaw_deg * M_PI / 360);
        hand.qz = std::sin(yaw_deg * M_PI / 360);
        dev::MvnStreamSettings st;
        st.message_type = type;
        st.character = static_cast<uint8_t>(ch);
        st.props = static_cast<uint8_t>(props);
        st.finger_segments = fingers ? 40 : 0;
        st.max_datagram_bytes = static_cast<std::size_t>(max_datagram);
        const auto parts = dev::mvn_pose_datagrams(st, sample, time_ms, segs);
        for (const auto& d : parts) send(d);
        if (mover) {
          if (stale_every > 0 && sample % static_cast<uint32_t>(stale_every) == 0)
            for (const auto& d : previous) sock.send_to(to, d.data(), d.size());
          previous = parts;
        }
        if (extras && sample % 10 == 1) {
          send(dev::mvn_meta_datagram(static_cast<uint8_t>(ch), sample, "operator" + std::to_string(ch)));
          send(dev::mvn_time_code_datagram(static_cast<uint8_t>(ch), sample, time_ms));
        }
      }
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
      std::this_thread::sleep_until(next);
    }
    std::fprintf(stderr, "xsens_emulator: %u samples, %lu datagrams\n", sample, datagrams);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "xsens_emulator: error: %s\n", e.what());
    return 2;
  }
}
