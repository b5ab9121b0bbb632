// haptic_driver: the serial-port and DDS shell of ArmbandLinkNode
// (bilateral_drivers/armband_link_node.hpp, where the behaviour is): /operator/haptic cues -> the
// armband's serial protocol (firmware/haptic_armband). Handshake (HELLO -> VERSION), START/STOP
// per cue with a sequence number, PING every 200 ms (the firmware stops its motors 0.5 s after
// the host goes silent), ACK/NACK/DONE counted, and reconnection when the port disappears and
// returns (DEVICE_LOST warning while it is gone). This file keeps the port (raw 115200 baud).
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/table_options.hpp"
#include "bilateral_drivers/armband_link_node.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/device_warning.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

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
  bd::ArgParser p("haptic_driver",
                  "Haptic armband driver: /operator/haptic -> serial frames (firmware/haptic_armband protocol);\n"
                  "DEVICE_LOST on /uav/warning while the armband is unreachable; reconnects by itself.");
  const app::TableOptions options(p, bilateral::drivers::driver_param_table("haptic_driver"));
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("haptic_driver", [&] {
    const std::string port_path = options.values().text("port");
    bd::Node node(opts);
    app::DdsBinder binder(node);
    binder.serve_parameters("haptic_driver", "", options.overrides());
    Port port;
    auto& link = binder.bind<bilateral::drivers::ArmbandLinkNode>([&](bilateral::drivers::ArmbandLinkNode::Outputs o) {
      o.write = [&](const uint8_t* b, std::size_t n) { return port.write_all(b, n); };
      return std::make_unique<bilateral::drivers::ArmbandLinkNode>(
          bilateral::drivers::ArmbandLinkNode::Config{port_path}, o, app::mono_now());
    });
    app::run_periodic(std::chrono::milliseconds(5), [&] {
      binder.guard().run([&] {
        const double t = app::mono_now();
        if (!port.is_open()) {
          if (!link.wants_open(t)) return;
          std::string why;
          if (!port.open(port_path, why)) {
            link.on_open_failed(why, t);
            return;
          }
          link.on_opened(t);
        }
        uint8_t buf[128];
        const ssize_t n = link.port_open() ? port.read_some(buf, sizeof buf) : 0;
        if (n < 0)
          link.on_port_gone(t);
        else
          link.on_bytes(buf, static_cast<std::size_t>(n), t);
        link.tick(t);
        if (!link.port_open()) port.close();  // lost: retried after a second
      });
      binder.announce_faults();
    });
    binder.guard().run([&] {
      const auto& c = link.counters();
      LOG_INFO("acks " << c.acks << ", nacks " << c.nacks << ", patterns done " << c.dones);
      node.set_exit_stat("cues_sent", std::to_string(c.cues_sent));
      node.set_exit_stat("cues_dropped", std::to_string(c.cues_dropped));
      node.set_exit_stat("cues_unidentified", std::to_string(c.cues_unidentified));
      node.set_exit_stat("acks", std::to_string(c.acks));
      node.set_exit_stat("nacks", std::to_string(c.nacks));
      link.stop();  // leave the armband quiet
    });
    return 0;
  });
}
