// bilateral_topic: the topic contract and the ROS 2 graph from a shell, for users without ROS 2.
//   list | echo TOPIC | pub TOPIC SAMPLE | hz TOPIC | nodes | node info NODE | param ...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <type_traits>
#include <vector>
#include <iostream>
#include <mutex>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/contract.hpp"
#include "bilateral_dds/message_text.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "graph_commands.hpp"

namespace bd = bilateral::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct Settings {
  std::string command, topic, sample, arg3, arg4;
  std::string type;  // override for topics outside the contract
  std::string qos;   // override of the QoS class
  bool json = false;
  bool stamp = false;  // pub: each sample's header stamped with the time of its write
  int count = 0;       // echo: stop after N (0 = unlimited); pub: N samples (default 1)
  double timeout = 0;  // echo/hz: stop after S seconds (0 = until Ctrl-C)
  double rate = 1.0;   // pub: samples per second when count > 1
  double wait_match = 3.0;
  double keep_alive = 0.5;
  double window = 1.0;  // hz: report period
  bd::NodeOptions node;
};

int cmd_list(const Settings& s) {
  std::printf("%-26s %-36s %-15s %-10s %s\n", "ROS topic", "type", "QoS", "rate", "DDS topic");
  for (const auto& t : bd::contract_topics()) {
    std::printf("%-26s %-36s %-15s %-10s %s\n", t.name.c_str(), t.type.c_str(), bd::to_string(t.qos), t.rate.c_str(),
                bd::dds_topic_name(s.node.ns, t.name).c_str());
  }
  return 0;
}

bool deadline_passed(Clock::time_point start, double timeout) {
  return timeout > 0 && Clock::now() - start > std::chrono::duration<double>(timeout);
}

template <class T>
int cmd_echo(const Settings& s, bd::QosClass q) {
  bd::Node node(s.node);
  std::mutex m;
  int received = 0;
  bd::Subscriber<T> sub(node, s.topic, q, [&](const T& msg) {
    std::lock_guard<std::mutex> lock(m);
    if (s.count > 0 && received >= s.count) return;
    ++received;
    const std::string json = bd::to_json(msg);
    if (s.json) {
      std::cout << json << std::endl;
    } else {
      YAML::Emitter e;
      e << YAML::Load(json);
      std::cout << e.c_str() << "\n---" << std::endl;
    }
    if (s.count > 0 && received >= s.count) bd::request_shutdown();
  });
  const auto start = Clock::now();
  while (!bd::wait_for_shutdown(std::chrono::milliseconds(50))) {
    if (deadline_passed(start, s.timeout)) break;
  }
  std::lock_guard<std::mutex> lock(m);
  if (s.count > 0 && received < s.count) {
    std::fprintf(stderr, "bilateral_topic: received %d of %d samples on %s before the timeout\n", received, s.count,
                 sub.dds_name().c_str());
    return 1;
  }
  return 0;
}

// Messages with a std_msgs/Header (their stamp can be set at each write).
template <class T, class = void>
struct HasHeader : std::false_type {};
template <class T>
struct HasHeader<T, std::void_t<decltype(std::declval<T&>().header().stamp())>> : std::true_type {};

void stamp_now(builtin_interfaces::msg::Time& t) {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
}

template <class T>
int cmd_pub(const Settings& s, bd::QosClass q) {
  T msg{};
  try {
    bd::from_yaml_text(s.sample, msg);
  } catch (const bd::MessageFormatError& e) {
    std::fprintf(stderr, "bilateral_topic: sample does not fit %s: %s\n",
                 bilateral_msgs_reflection::Reflect<T>::ros_name, e.what());
    return 2;
  }
  const std::string bad = bd::find_non_finite(msg);
  if (!bad.empty()) {
    std::fprintf(stderr, "bilateral_topic: field '%s' is not a finite number\n", bad.c_str());
    return 2;
  }
  bd::Node node(s.node);
  bd::Publisher<T> pub(node, s.topic, q);
  const auto start = Clock::now();
  while (pub.counters().matched.load() == 0 && !deadline_passed(start, s.wait_match) && !bd::shutdown_requested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (pub.counters().matched.load() == 0) {
    std::fprintf(stderr, "bilateral_topic: no subscriber matched %s within %.1f s; publishing anyway\n",
                 pub.dds_name().c_str(), s.wait_match);
  }
  if constexpr (HasHeader<T>::value) {
    if (s.stamp) stamp_now(msg.header().stamp());
  } else if (s.stamp) {
    std::fprintf(stderr, "bilateral_topic: %s has no header to stamp\n",
                 bilateral_msgs_reflection::Reflect<T>::ros_name);
    return 2;
  }
  const int n = s.count > 0 ? s.count : 1;
  const auto period = std::chrono::duration<double>(1.0 / (s.rate > 0 ? s.rate : 1.0));
  // Each write()'s duration: a write must not block its caller (a control loop), even when the
  // network is gone (tests/network: the link outage).
  std::vector<double> write_s;
  write_s.reserve(static_cast<std::size_t>(n));
  auto next = Clock::now();
  int published = 0, failed = 0;
  for (int i = 0; i < n && !bd::shutdown_requested(); ++i) {
    if constexpr (HasHeader<T>::value) {
      if (s.stamp) stamp_now(msg.header().stamp());
    }
    const auto w0 = Clock::now();
    const bool ok = pub.publish(msg);
    write_s.push_back(std::chrono::duration<double>(Clock::now() - w0).count());
    if (ok)
      ++published;
    else
      ++failed;
    // On a fixed schedule: a slow write does not shift the samples after it.
    next += std::chrono::duration_cast<Clock::duration>(period);
    if (i + 1 < n) std::this_thread::sleep_until(next);
  }
  // Give reliable/latched samples time to reach (late) readers before the writer disappears.
  bd::wait_for_shutdown(std::chrono::milliseconds(static_cast<int>(s.keep_alive * 1000)));
  std::fprintf(stderr, "bilateral_topic: published %d sample(s) on %s\n", published, pub.dds_name().c_str());
  if (s.json) {
    std::vector<double> sorted = write_s;
    std::sort(sorted.begin(), sorted.end());
    const double p50 = sorted.empty() ? 0 : sorted[sorted.size() / 2];
    const double max = sorted.empty() ? 0 : sorted.back();
    std::printf("{\"published\":%d,\"failed\":%d,\"matched\":%d,\"write_p50_s\":%.6f,\"write_max_s\":%.6f}\n",
                published, failed, static_cast<int>(pub.counters().matched.load()), p50, max);
  }
  return failed > 0 ? 1 : 0;
}

template <class T>
int cmd_hz(const Settings& s, bd::QosClass q) {
  bd::Node node(s.node);
  std::mutex m;
  std::deque<Clock::time_point> stamps;
  uint64_t total = 0;
  bd::Subscriber<T> sub(node, s.topic, q, [&](const T&) {
    std::lock_guard<std::mutex> lock(m);
    stamps.push_back(Clock::now());
    ++total;
  });
  const auto start = Clock::now();
  while (!bd::wait_for_shutdown(std::chrono::milliseconds(static_cast<int>(s.window * 1000)))) {
    std::lock_guard<std::mutex> lock(m);
    const auto now = Clock::now();
    while (!stamps.empty() && now - stamps.front() > std::chrono::duration<double>(s.window)) stamps.pop_front();
    std::printf("{\"topic\":\"%s\",\"rate_hz\":%.2f,\"window_s\":%.2f,\"total\":%llu}\n", s.topic.c_str(),
                static_cast<double>(stamps.size()) / s.window, s.window, static_cast<unsigned long long>(total));
    std::fflush(stdout);
    if (deadline_passed(start, s.timeout)) break;
  }
  return 0;
}

template <class F>
int dispatch(const std::string& type, F&& f) {
  int rc = -1;
  bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
    using T = typename decltype(tag)::type;
    if (rc == -1 && type == bilateral_msgs_reflection::Reflect<T>::ros_name) rc = f(tag);
  });
  if (rc == -1) {
    std::fprintf(stderr, "bilateral_topic: unknown message type '%s'\n", type.c_str());
    return 2;
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  bd::set_log_identity("bilateral_topic");
  Settings s;
  s.node.name = "bilateral_topic";
  bd::ArgParser p("bilateral_topic",
                  "Inspect and drive the topic contract without ROS 2.\n"
                  "  list                 the contract's topics, types and QoS\n"
                  "  echo TOPIC           print samples as YAML (or --json, one line each)\n"
                  "  pub TOPIC SAMPLE     publish SAMPLE given as YAML/JSON, e.g.\n"
                  "                       pub /uav/target '{point: {x: 1.0, y: 2.0}}'\n"
                  "  hz TOPIC             measure the rate of a topic\n"
                  "The ROS 2 graph, as ros2 node and ros2 param see it:\n"
                  "  nodes                         the nodes on the domain (their ros_discovery_info)\n"
                  "  node info NODE                a node's publishers, subscribers and services\n"
                  "  param list NODE               a node's parameters\n"
                  "  param get NODE NAME           a parameter's value\n"
                  "  param describe NODE NAME      its type, description, range, read-only\n"
                  "  param set NODE NAME VALUE     set it (VALUE as YAML: 0.4 double, 3 integer); exit 1 if refused\n"
                  "  (--timeout: how long to discover / wait for the answer, default 2 s; --json: one JSON line)");
  p.positional("COMMAND", "list, echo, pub, hz, nodes, node or param", &s.command);
  p.positional("TOPIC", "ROS topic name, e.g. /uav/state (node/param: the subcommand)", &s.topic, false);
  p.positional("SAMPLE", "pub: the sample as YAML or JSON (node/param: the node)", &s.sample, false);
  p.positional("NAME", "param get/set/describe: the parameter", &s.arg3, false);
  p.positional("VALUE", "param set: the value", &s.arg4, false);
  p.flag("--json", "echo: one JSON line per sample; pub: a JSON summary (writes' durations)", &s.json);
  p.flag("--stamp", "pub: stamp each sample's header with the wall-clock time of its write", &s.stamp);
  p.option("--count", "N", "echo: exit after N samples; pub: publish N samples (default 1)", &s.count);
  p.option("--timeout", "SECONDS", "echo/hz: stop after this long (default: until Ctrl-C)", &s.timeout);
  p.option("--rate", "HZ", "pub: rate when --count > 1 (default 1)", &s.rate);
  p.option("--wait-match", "SECONDS", "pub: wait this long for a subscriber first (default 3)", &s.wait_match);
  p.option("--keep-alive", "SECONDS", "pub: keep the writer this long after the last sample (default 0.5)",
           &s.keep_alive);
  p.option("--window", "SECONDS", "hz: averaging window and report period (default 1)", &s.window);
  p.option("--type", "ROS_TYPE", "message type for a topic outside the contract", &s.type);
  p.option("--qos", "CLASS", "QoS class override: state, command, latched, event, event_keep_all", &s.qos);
  p.dds_options(&s.node);
  p.parse(argc, argv);
  bd::install_shutdown_handlers();

  try {
    if (s.command == "list") return cmd_list(s);
    if (bd::is_graph_command(s.command)) {
      std::vector<std::string> args = {s.command};
      for (const auto* a : {&s.topic, &s.sample, &s.arg3, &s.arg4})
        if (!a->empty()) args.push_back(*a);
      try {
        return bd::run_graph_command(s.node, args, s.timeout, s.json);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "bilateral_topic: %s\n", e.what());
        return 2;
      }
    }
    if (s.command != "echo" && s.command != "pub" && s.command != "hz") {
      std::fprintf(stderr, "bilateral_topic: unknown command '%s' (list, echo, pub, hz, nodes, node, param)\n",
                   s.command.c_str());
      return 2;
    }
    if (s.topic.empty()) {
      std::fprintf(stderr, "bilateral_topic: %s needs a TOPIC\n", s.command.c_str());
      return 2;
    }
    const bd::ContractTopic* ct = bd::find_contract_topic(s.topic);
    std::string type = s.type;
    if (type.empty()) {
      if (ct == nullptr) {
        std::fprintf(stderr,
                     "bilateral_topic: '%s' is not a contract topic (see 'bilateral_topic list'); "
                     "give --type and --qos for other topics\n",
                     s.topic.c_str());
        return 2;
      }
      type = ct->type;
    }
    bd::QosClass q = ct != nullptr ? ct->qos : bd::QosClass::Event;
    if (!s.qos.empty()) q = bd::qos_class_from_string(s.qos);
    if (s.command == "pub" && s.sample.empty()) {
      std::fprintf(stderr, "bilateral_topic: pub needs a SAMPLE (YAML or JSON)\n");
      return 2;
    }
    return dispatch(type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      if (s.command == "echo") return cmd_echo<T>(s, q);
      if (s.command == "pub") return cmd_pub<T>(s, q);
      return cmd_hz<T>(s, q);
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bilateral_topic: error: %s\n", e.what());
    return 2;
  }
}
