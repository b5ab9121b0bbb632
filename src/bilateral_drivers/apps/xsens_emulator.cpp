// xsens_emulator: an MVN network streamer sending quaternion datagrams (type 02) of the
// 23-segment model at 100 Hz, with the right hand moving from --from to --to over --move
// seconds (then resting there). --garbage N makes every Nth datagram malformed; --stale-every N
// re-sends the previous datagram after every Nth (late and out of order).
#include <chrono>
#include <cstdio>
#include <vector>
#include <thread>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/udp.hpp"

namespace pr = bilateral::protocols;

int main(int argc, char** argv) {
  std::string host = "127.0.0.1";
  int port = pr::kMvnDefaultPort, garbage = 0, stale_every = 0;
  double fx = 0, fy = 0, tx = 1, ty = 1, move = 2.0, rate = 100;
  bilateral::dds::ArgParser p("xsens_emulator", "MVN network streamer emulator: a right hand moving along a line.");
  p.option("--host", "IPV4", "where to send (default 127.0.0.1)", &host);
  p.option("--port", "PORT", "UDP port (default 9763)", &port);
  p.option("--from-x", "M", "start of the hand (default 0)", &fx);
  p.option("--from-y", "M", "", &fy);
  p.option("--to-x", "M", "end of the hand (default 1)", &tx);
  p.option("--to-y", "M", "", &ty);
  p.option("--move", "SECONDS", "duration of the movement (default 2)", &move);
  p.option("--rate", "HZ", "datagrams per second (default 100)", &rate);
  p.option("--garbage", "N", "every Nth datagram is malformed (default 0: never)", &garbage);
  p.option("--stale-every", "N", "after every Nth datagram, send the previous one again (default 0: never)",
           &stale_every);
  p.parse(argc, argv);
  bilateral::dds::install_shutdown_handlers();
  try {
    pr::UdpSocket sock("0.0.0.0", 0);
    const sockaddr_in to = pr::UdpSocket::address(host, static_cast<uint16_t>(port));
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    int32_t sample = 0;
    std::vector<uint8_t> previous;
    while (!bilateral::dds::shutdown_requested()) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double a = move > 0 ? std::min(1.0, t / move) : 1.0;
      std::vector<pr::MvnItem> segs;
      for (int32_t id = 1; id <= 23; ++id) segs.push_back({id, 0.0f, 0.0f, 1.0f});
      segs[pr::kMvnRightHand - 1] = {pr::kMvnRightHand, static_cast<float>(fx + a * (tx - fx)),
                                     static_cast<float>(fy + a * (ty - fy)), 1.2f};
      auto bytes = pr::encode_mvn_quaternion(++sample, static_cast<uint32_t>(t * 1000), segs);
      if (garbage > 0 && sample % garbage == 0) bytes.resize(bytes.size() - 5);  // truncated
      sock.send_to(to, bytes.data(), bytes.size());
      if (stale_every > 0 && sample % stale_every == 0 && !previous.empty())
        sock.send_to(to, previous.data(), previous.size());
      previous = bytes;
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
      std::this_thread::sleep_until(next);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "xsens_emulator: error: %s\n", e.what());
    return 2;
  }
}
