// How a node class declares its ports, once, in the class (as an rclcpp component declares its
// publishers and subscriptions): a static member template
//
//   static constexpr const char* kName = "setpoint_selector";
//   template <class B>
//   static void declare_ports(B& b) {
//     b.output(topics::kSetpoint, &Outputs::setpoint);        // a member of the node's Outputs
//     b.input(topics::kState, &SetpointSelectorNode::on_state);
//     b.tick(&SetpointSelectorNode::tick);                     // every tick_period()
//     b.startup(&PathGeneratorNode::start);                    // once, before the first input
//     b.parameter("r_max", &SetpointSelectorNode::set_r_max); // a dynamic parameter's setter
//     b.faults(topics::kWarning, &Outputs::faults);           // a driver's device fault reports
//   }
//
// A binder is any class with those six members. Three exist: the DDS binder
// (bilateral_app/dds_binder.hpp: publishers and subscribers on one participant, the ticks on the
// wall clock, the setters behind the parameter services), the lockstep binder
// (bilateral_nodes/lockstep_binder.hpp: the same on LockstepBus in simulated time) and the
// PortList here, which only writes them down (the generated docs table, the binder test). So no
// shell and no runner names a topic or a handler: what a node reads and writes is this list.
// An input handler is on_x(const T&, double t), on_x(const T&) for one that needs no time, or
// on_x(const T&, const std::string& writer, double t) for a node that names who sent a refused
// value (the DDS writer's GUID; "" in lockstep). A `faults` port is a driver's FaultOutputs
// (bilateral_drivers/fault_outputs.hpp): the binders turn it into warnings on the topic with
// attach_fault_reports(), found through the FaultOutputs type. The declaration order is the binding order (the lockstep
// runs depend on it).
#pragma once
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "bilateral_dds/topics.hpp"
#include "bilateral_nodes/node_io.hpp"

namespace bilateral::nodes {

namespace topics = bilateral::dds::topics;

/// A binder's pass that handles some kinds of port ignores the others: it derives from this and
/// defines only the members it binds (they hide these).
struct IgnoredPorts {
  template <class TopicT, class Member>
  void output(const TopicT&, Member) {}
  template <class TopicT, class Member>
  void faults(const TopicT&, Member) {}
  template <class TopicT, class H>
  void input(const TopicT&, H) {}
  template <class F>
  void tick(F) {}
  template <class F>
  void startup(F) {}
  template <class F>
  void parameter(const char*, F) {}
};

/// What a node declares, as names: the docs table and the binder test read it.
struct PortList {
  std::string node;
  std::vector<std::string> inputs;   // topic names, in declaration order
  std::vector<std::string> outputs;  // topic names, in declaration order
  bool has_tick = false;
  bool has_startup = false;             // publishes at start-up (latched outputs a late joiner gets)
  std::vector<std::string> parameters;  // the dynamic parameters it applies at run time

  template <class TopicT, class Member>
  void output(const TopicT& t, Member) {
    add_output(t.name);
  }
  template <class TopicT, class Member>
  void faults(const TopicT& t, Member) {
    add_output(t.name);
  }
  template <class TopicT, class Handler>
  void input(const TopicT& t, Handler) {
    inputs.emplace_back(t.name);
  }
  /// An output topic once, however many ports write it (a driver's warnings and fault reports).
  void add_output(const std::string& name) {
    for (const auto& o : outputs)
      if (o == name) return;
    outputs.push_back(name);
  }
  template <class Tick>
  void tick(Tick) {
    has_tick = true;
  }
  template <class Start>
  void startup(Start) {
    has_startup = true;
  }
  template <class Setter>
  void parameter(const char* key, Setter) {
    parameters.emplace_back(key);
  }
};

/// Calls an input handler with what it takes (see above).
template <class Node, class H, class T>
void call_input(Node& n, const H& handler, const T& m, const std::string& writer, double t) {
  if constexpr (std::is_invocable_v<H, Node&, const T&, double>)
    std::invoke(handler, n, m, t);
  else if constexpr (std::is_invocable_v<H, Node&, const T&>)
    std::invoke(handler, n, m);
  else
    std::invoke(handler, n, m, writer, t);
}

/// The declaration of Node, written down.
template <class Node>
PortList port_list() {
  PortList l;
  l.node = Node::kName;
  Node::declare_ports(l);
  return l;
}

}  // namespace bilateral::nodes
