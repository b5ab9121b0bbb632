// The replay binder: builds one node class from its port declaration (bilateral_nodes/ports.hpp)
// for a replay of a recording: each declared input takes the recorded CDR bytes of its topic,
// decoded into the topic's type, at the recorded time; each declared output is captured as CDR
// bytes with the time of the event that produced it; the start-up and the tick are called when
// the replay says. The third binder of the declarations beside the DDS and the lockstep ones, so
// a replayed node reads and writes exactly what the executables' node reads and writes.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bilateral_dds/cdr.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::replay {

struct CapturedSample {
  double t;
  std::vector<uint8_t> cdr;
};

class ReplayBinder {
 public:
  template <class Node, class Make>
  Node& bind(Make make) {
    if (node_) throw std::logic_error("ReplayBinder: one node per binder");
    name_ = Node::kName;
    typename Node::Outputs out{};
    OutputFill<Node> fill{{}, *this, out};
    Node::declare_ports(fill);
    std::shared_ptr<Node> n(make(std::move(out)));
    node_ = n;
    PortBind<Node> ports{{}, *this, *n};
    Node::declare_ports(ports);
    return *n;
  }

  const std::string& node_name() const { return name_; }
  bool takes(const std::string& topic) const { return inputs_.count(topic) > 0; }
  std::vector<std::string> input_topics() const {
    std::vector<std::string> v;
    for (const auto& [t, f] : inputs_) v.push_back(t);
    return v;
  }
  const std::vector<std::string>& output_topics() const { return output_order_; }
  bool has_tick() const { return static_cast<bool>(tick_); }
  double tick_period() const { return tick_period_; }

  /// A recorded sample of an input topic at time t; false when its bytes do not decode.
  bool deliver(const std::string& topic, const std::vector<uint8_t>& cdr, double t) {
    now_ = t;
    return inputs_.at(topic)(cdr, t);
  }
  void start(double t) {
    now_ = t;
    if (startup_) startup_(t);
  }
  void tick(double t) {
    now_ = t;
    if (tick_) tick_(t);
  }
  /// Everything the node published, per topic, in order.
  const std::map<std::string, std::vector<CapturedSample>>& outputs() const { return outputs_; }

 private:
  template <class Node>
  struct OutputFill : nodes::IgnoredPorts {
    ReplayBinder& b;
    typename Node::Outputs& out;
    template <class TopicT, class Member>
    void output(const TopicT& topic, Member member) {
      using T = typename TopicT::Type;
      const std::string name = topic.name;
      ReplayBinder* binder = &b;
      b.output_order_.push_back(name);
      b.outputs_[name];
      out.*member = [binder, name](const T& msg) {
        std::vector<uint8_t> bytes;
        if (dds::to_cdr(msg, bytes)) binder->outputs_[name].push_back({binder->now_, std::move(bytes)});
      };
    }
  };
  template <class Node>
  struct PortBind : nodes::IgnoredPorts {
    ReplayBinder& b;
    Node& n;
    template <class TopicT, class H>
    void input(const TopicT& topic, H handler) {
      using T = typename TopicT::Type;
      Node* node = &n;
      b.inputs_[topic.name] = [node, handler](const std::vector<uint8_t>& cdr, double t) {
        T msg;
        if (!dds::from_cdr(cdr, msg)) return false;
        nodes::call_input(*node, handler, msg, std::string(), t);
        return true;
      };
    }
    template <class F>
    void tick(F f) {
      Node* node = &n;
      b.tick_period_ = n.tick_period();
      b.tick_ = [node, f](double t) { std::invoke(f, *node, t); };
    }
    template <class F>
    void startup(F f) {
      Node* node = &n;
      b.startup_ = [node, f](double t) { std::invoke(f, *node, t); };
    }
  };

  std::string name_;
  std::shared_ptr<void> node_;
  double now_ = 0;
  std::map<std::string, std::function<bool(const std::vector<uint8_t>&, double)>> inputs_;
  std::vector<std::string> output_order_;
  std::map<std::string, std::vector<CapturedSample>> outputs_;
  std::function<void(double)> startup_, tick_;
  double tick_period_ = 0;
};

}  // namespace bilateral::replay
