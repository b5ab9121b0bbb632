// haptic_driver: /operator/haptic cues -> the armband's serial protocol (firmware/haptic_armband).
// Handshake (HELLO -> VERSION), START/STOP per cue with a sequence number, PING every 200 ms
// (the firmware stops its motors 0.5 s after the host goes silent), ACK/NACK/DONE reported,
// and reconnection when the port disappears and returns (DEVICE_LOST warning while it is gone).
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_dds/pubsub.hpp"

extern "C" {
#include "protocol.h"
}

namespace bd = bilateral::dds;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;

namespace {
class Port {
 public:
  ~Port() { close(); }
  bool open(const std::string& path, std::string& why) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) {
      why = std::strerror(errno);
      return false;
    }
    termios t{};
    if (tcgetattr(fd_, &t) == 0) {
      cfmakeraw(&t);
      cfsetispeed(&t, B115200);
      cfsetospeed(&t, B115200);
      tcsetattr(fd_, TCSANOW, &t);
    }
    return true;
  }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool is_open() const { return fd_ >= 0; }
  bool write_all(const uint8_t* b, size_t n) { return fd_ >= 0 && ::write(fd_, b, n) == static_cast<ssize_t>(n); }
  // Bytes available now; -1 when the port is gone.
  ssize_t read_some(uint8_t* b, size_t n) {
    const ssize_t r = ::read(fd_, b, n);
    if (r > 0) return r;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return 0;
    return -1;
  }

 private:
  int fd_ = -1;
};
}  // namespace

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "haptic_driver";
  std::string port_path = "/dev/ttyACM0";
  bd::ArgParser p("haptic_driver",
                  "Haptic armband driver: /operator/haptic -> serial frames (firmware/haptic_armband protocol);\n"
                  "DEVICE_LOST on /uav/warning while the armband is unreachable; reconnects by itself.");
  p.option("--port", "PATH", "serial port of the Arduino (default /dev/ttyACM0; a pty of haptic_sim works too)",
           &port_path);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("haptic_driver", [&] {
    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, bd::topics::kWarning);
    std::mutex m;
    std::deque<bilateral_msgs::msg::HapticCue> queue;
    bd::Subscriber<bilateral_msgs::msg::HapticCue> cue_sub(node, bd::topics::kHaptic,
                                                           [&](const bilateral_msgs::msg::HapticCue& c) {
                                                             std::lock_guard<std::mutex> l(m);
                                                             if (queue.size() < 16) queue.push_back(c);
                                                           });
    Port port;
    proto_parser parser;
    proto_parser_init(&parser);
    bool connected = false, lost_reported = false;
    double next_try = 0, hello_sent = 0, last_ping = 0;
    uint8_t seq = 0;
    uint64_t acks = 0, nacks = 0, dones = 0;
    const double t0 = app::mono_now();
    auto now_ms = [&] { return static_cast<uint32_t>((app::mono_now() - t0) * 1000); };
    auto send = [&](uint8_t cmd, std::initializer_list<uint8_t> payload) {
      uint8_t buf[PROTO_MAX_LEN + 4];
      const std::vector<uint8_t> pl(payload);
      const size_t n = proto_encode(cmd, pl.data(), static_cast<uint8_t>(pl.size()), buf);
      return port.write_all(buf, n);
    };
    auto lost = [&](const std::string& why) {
      port.close();
      connected = false;
      next_try = app::mono_now() + 1.0;
      if (!lost_reported) {
        LOG_WARN("armband on " << port_path << " lost: " << why);
        warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_ERROR, true, {0, 0}, "haptic_driver",
                                           "haptic armband unreachable on " + port_path + ": " + why));
        lost_reported = true;
      }
    };
    app::run_periodic(std::chrono::milliseconds(5), [&] {
      const double t = app::mono_now();
      if (!port.is_open()) {
        if (t < next_try) return;
        std::string why;
        if (!port.open(port_path, why)) {
          lost("cannot open (" + why + ")");
          return;
        }
        proto_parser_init(&parser);
        send(PROTO_HELLO, {PROTO_VERSION});
        hello_sent = t;
      }
      uint8_t buf[128];
      const ssize_t n = port.read_some(buf, sizeof buf);
      if (n < 0) {
        lost("port closed");
        return;
      }
      for (ssize_t i = 0; i < n; ++i) {
        proto_frame f;
        const proto_result r = proto_feed(&parser, buf[i], now_ms(), &f);
        if (r == PROTO_GOT_ERROR) LOG_WARN("garbled reply from the armband (error " << int(parser.error) << ")");
        if (r != PROTO_GOT_FRAME) continue;
        if (f.cmd == PROTO_VERSION_REPLY && f.len >= 3) {
          if (f.payload[0] != PROTO_VERSION) {
            lost("protocol version " + std::to_string(f.payload[0]) + ", expected " + std::to_string(PROTO_VERSION));
            return;
          }
          connected = true;
          LOG_INFO("armband connected on " << port_path << ": firmware " << int(f.payload[1]) << "."
                                           << int(f.payload[2]));
          if (lost_reported) {
            warn_pub.publish(app::make_warning(WC::DEVICE_LOST, WC::SEVERITY_INFO, false, {0, 0}, "haptic_driver",
                                               "haptic armband back on " + port_path));
            lost_reported = false;
          }
        } else if (f.cmd & PROTO_ACK_MASK && f.cmd != PROTO_NACK && f.cmd != PROTO_DONE) {
          ++acks;
        } else if (f.cmd == PROTO_NACK && f.len >= 2) {
          ++nacks;
          LOG_WARN("armband refused command 0x" << std::hex << int(f.payload[1]) << std::dec << " (error "
                                                << int(f.payload[0]) << ")");
        } else if (f.cmd == PROTO_DONE) {
          ++dones;
        }
      }
      if (!connected) {
        if (t - hello_sent > 0.5) lost("no answer to HELLO");  // not our firmware, or not running
        return;
      }
      std::deque<bilateral_msgs::msg::HapticCue> cues;
      {
        std::lock_guard<std::mutex> l(m);
        cues.swap(queue);
      }
      for (const auto& c : cues) {
        const bool ok = c.pattern() == 0 ? send(PROTO_STOP, {++seq})
                                         : send(PROTO_START_PATTERN, {++seq, c.pattern(), c.intensity()});
        if (!ok) {
          lost("write failed");
          return;
        }
        LOG_INFO("cue " << c.cue_number() << ": pattern " << int(c.pattern()) << " (seq " << int(seq) << ")");
      }
      if (t - last_ping >= 0.2) {
        last_ping = t;
        if (!send(PROTO_PING, {++seq})) lost("write failed");
      }
    });
    LOG_INFO("acks " << acks << ", nacks " << nacks << ", patterns done " << dones);
    if (port.is_open()) send(PROTO_STOP, {++seq});  // leave the armband quiet
    return 0;
  });
}
