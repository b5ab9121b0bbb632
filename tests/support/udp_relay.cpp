// udp_relay: a lossy link for the driver tests. It sits between a driver and its device (or
// device emulator): datagrams the driver sends to --listen go on to --to from the relay's own
// socket, and the device's answers to that socket go back to the driver's last address. One
// direction (--impair up: driver -> device, down: device -> driver) suffers what the options ask:
//   --drop-first-matching TEXT  drop the first datagram that contains TEXT (one chosen datagram);
//                               the time until the next one with TEXT passes is "resent_after_ms"
//   --drop-every N              drop every Nth datagram
//   --delay-ms MS               deliver every datagram MS late (order kept)
//   --duplicate-every N         send every Nth datagram twice
//   --reorder-every N           hold every Nth datagram back and send it after the next one
//   --silence-at S --silence-ms MS   from S seconds after the first datagram, drop everything
//                                    for MS (a link outage; both directions)
// At exit (SIGTERM/SIGINT) it writes one JSON line of counters to stdout (and --stats FILE).
// Loopback only by default; every loop is bounded by the process's lifetime (the test stops it).
#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <string>
#include <vector>

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;
double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

int udp_socket(const std::string& ip, int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  if (fd < 0 || ::inet_pton(AF_INET, ip.c_str(), &a.sin_addr) != 1 ||
      ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    std::fprintf(stderr, "udp_relay: cannot bind %s:%d: %s\n", ip.c_str(), port, std::strerror(errno));
    std::exit(2);
  }
  return fd;
}

struct Pending {
  double due;
  std::vector<uint8_t> bytes;
  bool up;
};

struct Options {
  std::string bind = "127.0.0.1", to_host = "127.0.0.1", drop_match, stats;
  int listen = 0, to_port = 0, drop_every = 0, duplicate_every = 0, reorder_every = 0;
  double delay_ms = 0, silence_at = -1, silence_ms = 0;
  bool impair_up = false, impair_down = true;
};

[[noreturn]] void usage(int rc) {
  std::fputs(
      "usage: udp_relay --listen PORT --to HOST:PORT [--bind IPV4] [--impair up|down|both]\n"
      "       [--drop-first-matching TEXT] [--drop-every N] [--delay-ms MS] [--duplicate-every N]\n"
      "       [--reorder-every N] [--silence-at S --silence-ms MS] [--stats FILE]\n"
      "A lossy UDP link between a driver (sending to --listen) and its device (--to).\n",
      rc == 0 ? stdout : stderr);
  std::exit(rc);
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "udp_relay: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") usage(0);
    if (a == "--listen")
      o.listen = std::atoi(value().c_str());
    else if (a == "--bind")
      o.bind = value();
    else if (a == "--to") {
      const std::string v = value();
      const auto c = v.rfind(':');
      if (c == std::string::npos) usage(2);
      o.to_host = v.substr(0, c);
      o.to_port = std::atoi(v.c_str() + c + 1);
    } else if (a == "--impair") {
      const std::string v = value();
      o.impair_up = v == "up" || v == "both";
      o.impair_down = v == "down" || v == "both";
      if (!o.impair_up && !o.impair_down) usage(2);
    } else if (a == "--drop-first-matching")
      o.drop_match = value();
    else if (a == "--drop-every")
      o.drop_every = std::atoi(value().c_str());
    else if (a == "--delay-ms")
      o.delay_ms = std::atof(value().c_str());
    else if (a == "--duplicate-every")
      o.duplicate_every = std::atoi(value().c_str());
    else if (a == "--reorder-every")
      o.reorder_every = std::atoi(value().c_str());
    else if (a == "--silence-at")
      o.silence_at = std::atof(value().c_str());
    else if (a == "--silence-ms")
      o.silence_ms = std::atof(value().c_str());
    else if (a == "--stats")
      o.stats = value();
    else {
      std::fprintf(stderr, "udp_relay: unknown option '%s'\n", a.c_str());
      usage(2);
    }
  }
  if (o.listen <= 0 || o.listen > 65535 || o.to_port <= 0 || o.to_port > 65535) usage(2);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  const int front = udp_socket(o.bind, o.listen);  // the driver's side
  const int back = udp_socket(o.bind, 0);          // the device's side
  sockaddr_in device{}, driver{};
  device.sin_family = AF_INET;
  device.sin_port = htons(static_cast<uint16_t>(o.to_port));
  ::inet_pton(AF_INET, o.to_host.c_str(), &device.sin_addr);
  bool have_driver = false, matched = false;
  uint64_t n_up = 0, n_down = 0, seen = 0, dropped = 0, duplicated = 0, reordered = 0, silenced = 0, sent = 0;
  double first = -1, dropped_at = -1, resent_after_ms = -1;
  std::deque<Pending> queue;
  std::vector<Pending> held;  // reordered: waits for the next datagram of its direction
  auto send = [&](const Pending& p) {
    if (p.up) {
      ::sendto(back, p.bytes.data(), p.bytes.size(), 0, reinterpret_cast<const sockaddr*>(&device), sizeof device);
    } else if (have_driver) {
      ::sendto(front, p.bytes.data(), p.bytes.size(), 0, reinterpret_cast<const sockaddr*>(&driver), sizeof driver);
    }
    ++sent;
  };
  std::vector<uint8_t> buf(65536);
  while (!g_stop) {
    pollfd p[2] = {{front, POLLIN, 0}, {back, POLLIN, 0}};
    ::poll(p, 2, 1);
    const double t = now_s();
    for (int k = 0; k < 2; ++k) {
      if (!(p[k].revents & POLLIN)) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(p[k].fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) continue;
      const bool up = k == 0;
      if (up) {
        driver = from;
        have_driver = true;
        ++n_up;
      } else {
        ++n_down;
      }
      if (first < 0) first = t;
      Pending d{t, std::vector<uint8_t>(buf.begin(), buf.begin() + n), up};
      if (o.silence_at >= 0 && t - first >= o.silence_at && t - first < o.silence_at + o.silence_ms / 1000) {
        ++silenced;
        continue;
      }
      const bool impaired = up ? o.impair_up : o.impair_down;
      if (!impaired) {
        send(d);
        continue;
      }
      ++seen;
      if (!o.drop_match.empty() && !matched &&
          std::string(d.bytes.begin(), d.bytes.end()).find(o.drop_match) != std::string::npos) {
        matched = true;
        dropped_at = t;
        ++dropped;
        continue;
      }
      if (matched && resent_after_ms < 0 &&
          std::string(d.bytes.begin(), d.bytes.end()).find(o.drop_match) != std::string::npos)
        resent_after_ms = 1000 * (t - dropped_at);
      if (o.drop_every > 0 && seen % static_cast<uint64_t>(o.drop_every) == 0) {
        ++dropped;
        continue;
      }
      d.due = t + o.delay_ms / 1000;
      if (o.reorder_every > 0 && seen % static_cast<uint64_t>(o.reorder_every) == 0) {
        held.push_back(d);
        ++reordered;
        continue;
      }
      queue.push_back(d);
      if (o.duplicate_every > 0 && seen % static_cast<uint64_t>(o.duplicate_every) == 0) {
        queue.push_back(d);
        ++duplicated;
      }
      for (auto& h : held) {  // after the next datagram of its direction
        h.due = d.due;
        queue.push_back(h);
      }
      held.clear();
    }
    while (!queue.empty() && queue.front().due <= now_s()) {
      send(queue.front());
      queue.pop_front();
    }
  }
  char line[512];
  std::snprintf(line, sizeof line,
                "{\"up\":%llu,\"down\":%llu,\"impaired_seen\":%llu,\"dropped\":%llu,\"duplicated\":%llu,"
                "\"reordered\":%llu,\"silenced\":%llu,\"sent\":%llu,\"matched\":%s,\"resent_after_ms\":%.1f,"
                "\"dropped_at_steady_s\":%.6f}",
                static_cast<unsigned long long>(n_up), static_cast<unsigned long long>(n_down),
                static_cast<unsigned long long>(seen), static_cast<unsigned long long>(dropped),
                static_cast<unsigned long long>(duplicated), static_cast<unsigned long long>(reordered),
                static_cast<unsigned long long>(silenced), static_cast<unsigned long long>(sent),
                matched ? "true" : "false", resent_after_ms, dropped_at);
  std::puts(line);
  if (!o.stats.empty()) std::ofstream(o.stats) << line << "\n";
  ::close(front);
  ::close(back);
  return 0;
}
