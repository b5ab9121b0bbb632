// replay: publishes a recording back onto DDS with its original timing (scaled by --rate),
// optionally only some topics, e.g. to drive the GUI or a component offline.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/cdr.hpp"
#include "bilateral_dds/contract.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_mcap/mcap.hpp"

namespace bd = bilateral::dds;

namespace {
// A publisher for one recorded channel: CDR bytes -> T -> DDS.
struct Sink {
  virtual ~Sink() = default;
  virtual bool publish(const std::vector<uint8_t>& cdr) = 0;
};
template <class T>
struct TypedSink : Sink {
  TypedSink(bd::Node& n, const std::string& topic, bd::QosClass q) : pub(n, topic, q) {}
  bool publish(const std::vector<uint8_t>& cdr) override {
    T msg;
    return bd::from_cdr(cdr, msg) && pub.publish(msg);
  }
  bd::Publisher<T> pub;
};
}  // namespace

int main(int argc, char** argv) {
  bd::set_log_identity("replay");
  bd::NodeOptions opts;
  opts.name = "replay";
  std::string file, topics;
  double rate = 1.0, wait = 1.0;
  bd::ArgParser p("replay", "Publishes a recording (MCAP from the recorder) back onto DDS with its original timing.");
  p.positional("RECORDING", "the MCAP file", &file);
  p.option("--rate", "FACTOR", "speed factor (default 1 = real time; 2 = twice as fast)", &rate);
  p.option("--topics", "LIST", "comma-separated topics to replay (default: all recorded contract topics)", &topics);
  p.option("--wait", "SECONDS", "time for subscribers to match before the first sample (default 1)", &wait);
  p.dds_options(&opts);
  p.parse(argc, argv);
  bd::install_shutdown_handlers();
  try {
    if (!(rate > 0)) throw std::invalid_argument("--rate must be positive");
    const auto rec = bilateral::mcap::read_file(file);
    if (rec.messages.empty()) throw std::runtime_error("'" + file + "' holds no messages (" + rec.error + ")");
    if (!rec.complete) LOG_WARN("'" << file << "' is incomplete (" << rec.error << "): replaying what is readable");
    std::set<std::string> only;
    if (!topics.empty()) {
      std::stringstream ss(topics);
      std::string t;
      while (std::getline(ss, t, ',')) only.insert(t);
    }
    bd::Node node(opts);
    std::map<uint16_t, std::unique_ptr<Sink>> sinks;
    for (const auto& ch : rec.channels) {
      const auto* ct = bd::find_contract_topic(ch.topic);
      if (ct == nullptr || (!only.empty() && !only.count(ch.topic))) continue;
      bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
        using T = typename decltype(tag)::type;
        if (ct->type == bilateral_msgs_reflection::Reflect<T>::ros_name) {
          sinks[ch.id] = std::make_unique<TypedSink<T>>(node, ct->name, ct->qos);
        }
      });
    }
    if (sinks.empty()) throw std::runtime_error("no replayable contract topic in '" + file + "'");
    bd::wait_for_shutdown(std::chrono::milliseconds(static_cast<int>(wait * 1000)));
    const uint64_t t0 = rec.messages.front().log_time;
    const auto start = std::chrono::steady_clock::now();
    std::size_t sent = 0;
    for (const auto& m : rec.messages) {
      if (bd::shutdown_requested()) break;
      auto it = sinks.find(m.channel_id);
      if (it == sinks.end()) continue;
      const auto due = start + std::chrono::nanoseconds(static_cast<int64_t>((m.log_time - t0) / rate));
      std::this_thread::sleep_until(due);
      sent += it->second->publish(m.data) ? 1 : 0;
    }
    std::fprintf(stderr, "replay: %zu message(s) published from %s\n", sent, file.c_str());
    bd::wait_for_shutdown(std::chrono::milliseconds(500));  // let reliable samples drain
    return 0;
  } catch (const bd::DdsSetupError& e) {
    LOG_ERROR(e.what());
    return 2;
  } catch (const std::exception& e) {
    LOG_ERROR(e.what());
    return 2;
  }
}
