// Test helper process: for every message type T, subscribes /test/<Name> and republishes
// each sample unchanged on /test/<Name>/echo. Runs until SIGTERM.
#include <memory>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/shutdown.hpp"

namespace bd = bilateral::dds;

int main(int argc, char** argv) {
  bd::set_log_identity("dds_echo_peer");
  bd::NodeOptions opts;
  opts.name = "dds_echo_peer";
  bd::ArgParser p("dds_echo_peer", "Echoes /test/<Type> to /test/<Type>/echo for every message type.");
  p.dds_options(&opts);
  p.parse(argc, argv);
  bd::install_shutdown_handlers();
  try {
    bd::Node node(opts);
    std::vector<std::shared_ptr<void>> keep;
    bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
      using T = typename decltype(tag)::type;
      std::string name = bilateral_msgs_reflection::Reflect<T>::ros_name;
      name = "/test/" + name.substr(name.rfind('/') + 1);
      auto pub = std::make_shared<bd::Publisher<T>>(node, name + "/echo", bd::QosClass::Event);
      auto sub =
          std::make_shared<bd::Subscriber<T>>(node, name, bd::QosClass::Event, [pub](const T& m) { pub->publish(m); });
      keep.push_back(sub);
      keep.push_back(pub);
    });
    while (!bd::wait_for_shutdown(std::chrono::milliseconds(100))) {
    }
    // Subscribers first: their callbacks use the publishers.
    for (std::size_t i = 0; i < keep.size(); i += 2) keep[i].reset();
    keep.clear();
  } catch (const std::exception& e) {
    LOG_ERROR(e.what());
    return 2;
  }
  return 0;
}
