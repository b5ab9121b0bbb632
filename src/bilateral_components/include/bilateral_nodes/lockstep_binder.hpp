// The lockstep binder: builds a node class from its port declaration (bilateral_nodes/ports.hpp)
// on a LockstepBus, in simulated time: each declared output a bus publisher, each declared input
// a bus subscription, its start-up and its tick scheduled by start(). The Monte Carlo runner
// binds every node with it, so it runs the nodes with exactly the ports the DDS binder gives the
// executables. Binding order is subscription order (events of one instant run in that order).
// A binder with a prefix binds every port under it ("/uav2" + /uav/state), a fleet-wide topic
// (/fleet/position) as it is: several binders on one bus fly a fleet, as the DDS binder's do.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bilateral_nodes/lockstep_bus.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class LockstepBinder {
 public:
  explicit LockstepBinder(LockstepBus& bus, std::string prefix = "") : bus_(bus), prefix_(std::move(prefix)) {}

  /// Builds the node with make(Outputs) (its declared outputs on the bus) and subscribes its
  /// declared inputs. Its tick runs at phase, phase + tick_period(), ... once start() is called.
  template <class Node, class Make>
  Node& bind(Make make, double phase = 0.0) {
    PortList record;
    record.node = Node::kName;
    typename Node::Outputs out{};
    OutputFill<Node> fill{{}, *this, out, record};
    Node::declare_ports(fill);
    std::shared_ptr<Node> n(make(std::move(out)));
    PortBind<Node> ports{{}, *this, *n, phase, record};
    Node::declare_ports(ports);
    nodes_.push_back(n);
    bound_.push_back(std::move(record));
    return *n;
  }
  /// The start-ups in binding order, at the bus's time now, then every tick's schedule.
  void start() {
    for (auto& s : startups_) s(bus_.now());
    for (auto& t : ticks_) bus_.every(t.period, t.phase, t.run);
  }
  /// What each node was bound with, in binding order.
  const std::vector<PortList>& bound() const { return bound_; }

 private:
  struct Tick {
    double period, phase;
    std::function<void(double)> run;
  };
  template <class Node>
  struct OutputFill : IgnoredPorts {  // the outputs; the rest once the node exists
    LockstepBinder& b;
    typename Node::Outputs& out;
    PortList& record;
    template <class TopicT, class Member>
    void output(const TopicT& topic, Member member) {
      out.*member = b.bus_.template publisher<typename TopicT::Type>(b.prefixed(topic));
      record.add_output(topic.name);
    }
    template <class TopicT, class Member>
    void faults(const TopicT& topic, Member member) {
      b.nodes_.push_back(attach_fault_reports(b.bus_.template publisher<typename TopicT::Type>(b.prefixed(topic)),
                                              Node::kName, out.*member));
      record.add_output(topic.name);
    }
  };
  template <class Node>
  struct PortBind : IgnoredPorts {  // inputs, tick, start-up, setters
    LockstepBinder& b;
    Node& n;
    double phase;
    PortList& record;
    template <class TopicT, class H>
    void input(const TopicT& topic, H handler) {
      using T = typename TopicT::Type;
      Node* node = &n;
      b.bus_.template subscribe<T>(b.prefixed(topic), [node, handler](const T& m, double t) {
        call_input(*node, handler, m, std::string(), t);  // no DDS writer to name
      });
      record.inputs.emplace_back(topic.name);
    }
    template <class F>
    void tick(F f) {
      Node* node = &n;
      b.ticks_.push_back({n.tick_period(), phase, [node, f](double t) { std::invoke(f, *node, t); }});
      record.has_tick = true;
    }
    template <class F>
    void startup(F f) {
      Node* node = &n;
      b.startups_.push_back([node, f](double t) { std::invoke(f, *node, t); });
      record.has_startup = true;
    }
    template <class F>
    void parameter(const char* key, F) {
      record.parameters.emplace_back(key);  // lockstep values come from the files, fixed per run
    }
  };

  template <class TopicT>
  std::string prefixed(const TopicT& topic) const {
    return topic.fleet_wide ? std::string(topic.name) : prefix_ + topic.name;
  }
  LockstepBus& bus_;
  const std::string prefix_;
  std::vector<std::shared_ptr<void>> nodes_;
  std::vector<std::function<void(double)>> startups_;
  std::vector<Tick> ticks_;
  std::vector<PortList> bound_;
};

}  // namespace bilateral::nodes
