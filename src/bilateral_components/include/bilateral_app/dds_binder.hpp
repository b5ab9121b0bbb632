// The DDS binder: builds a node class from its port declaration (bilateral_nodes/ports.hpp) on
// one participant: each declared output a Publisher of its contract topic (published after the
// node's lock is released, GuardedNode), each declared input a Subscriber calling the handler
// under the lock with the monotonic time, the start-up run at once (before any subscriber
// exists, so its latched outputs are the first samples), the tick every tick_period() by run(),
// and the declared setters behind the parameter services. Every executable and
// bilateral_container bind their node with it; the lockstep runner binds the same declarations
// with LockstepBinder. A binder with a prefix binds every port under it ("/uav2" + /uav/state):
// several binders on one participant serve one node each for several UAVs' namespaces (the
// fleet's one supervisor, operator_sim --fleet).
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::app {

class DdsBinder {
 public:
  explicit DdsBinder(dds::Node& participant, std::string prefix = "")
      : participant_(participant), prefix_(std::move(prefix)) {}
  /// A node's device fault counts go to the exit statistics ("device_faults").
  ~DdsBinder() {
    if (fault_stats_) participant_.set_exit_stat("device_faults", fault_stats_());
  }
  DdsBinder(const DdsBinder&) = delete;
  DdsBinder& operator=(const DdsBinder&) = delete;

  /// A declared port someone else serves (operator_sim's emulated devices): not bound, its
  /// Output stays empty (the node must not call it) and no endpoint is made.
  void leave_unbound(const std::string& topic) { unbound_.insert(topic); }

  /// Builds the node with make(Outputs) (its declared outputs bound to publishers), runs its
  /// start-up and subscribes its declared inputs. One node per binder.
  template <class Node, class Make>
  Node& bind(Make make) {
    if (node_) throw std::logic_error("DdsBinder: one node per participant");
    bound_.node = Node::kName;
    typename Node::Outputs out{};
    OutputFill<Node> fill{{}, *this, out};
    Node::declare_ports(fill);
    std::shared_ptr<Node> n(make(std::move(out)));
    node_ = n;
    for (int pass : {0, 1}) {  // the start-up before the first subscriber, then the rest
      PortBind<Node> ports{{}, *this, *n, pass};
      Node::declare_ports(ports);
    }
    return *n;
  }

  /// The node's parameter services over its table (resolved from config_file and overrides);
  /// a set of a dynamic parameter is applied at once by the setter its node declares. Throws
  /// std::logic_error when the table's dynamic keys and the declared setters disagree.
  void serve_parameters(const std::string& component, const std::string& config_file,
                        const std::vector<std::string>& overrides);

  /// Runs the declared tick every tick_period() (or only waits, for a node without one) until
  /// shutdown is requested or until() holds after a tick.
  void run(const std::function<bool()>& until = {});

  /// A driver's open fault episodes published again when more readers matched its warning
  /// writer since the last call (a GUI or monitor that joined after the fault was found).
  /// Returns how many warnings it sent; call it from the driver's loop.
  int announce_faults() {
    if (!announce_faults_) return 0;
    int n = 0;
    guard_.run([&] { n = announce_faults_(); });
    return n;
  }

  /// How many readers the writer of a declared output has matched (0 for a topic the node does
  /// not publish): a shell that must not publish before its readers exist waits on it.
  uint64_t matched_readers(const std::string& topic) const {
    const auto it = matched_.find(topic);
    return it == matched_.end() ? 0 : it->second();
  }

  /// Waits until the writer of the declared output `topic` has matched `readers` readers, at
  /// most `deadline` (or until shutdown is requested): a shell whose first samples must reach
  /// every reader (a recording from the first sample) calls it before run(). Logs the outcome
  /// and returns the readers matched.
  uint64_t wait_for_readers(const std::string& topic, uint64_t readers,
                            std::chrono::seconds deadline = std::chrono::seconds(30)) const;

  GuardedNode& guard() { return guard_; }
  /// What was bound (the binder test compares it with the declaration).
  const nodes::PortList& bound() const { return bound_; }

 private:
  // One writer per topic, however many ports write it (a driver's warnings and fault reports).
  template <class T>
  std::shared_ptr<dds::Publisher<T>> writer_for(const dds::Topic<T>& topic) {
    auto it = writers_.find(topic.name);
    if (it != writers_.end()) return std::static_pointer_cast<dds::Publisher<T>>(it->second);
    auto pub = std::make_shared<dds::Publisher<T>>(participant_, prefixed(topic), topic.qos);
    writers_[topic.name] = pub;
    dds::Publisher<T>* raw = pub.get();
    matched_[topic.name] = [raw] { return raw->counters().matched.load(); };
    bound_.add_output(topic.name);
    return pub;
  }
  template <class Node>
  struct OutputFill : nodes::IgnoredPorts {  // the outputs; the rest once the node exists
    DdsBinder& b;
    typename Node::Outputs& out;
    template <class TopicT, class Member>
    void output(const TopicT& topic, Member member) {
      using T = typename TopicT::Type;
      if (b.unbound_.count(topic.name)) return;
      auto pub = b.writer_for(topic);
      out.*member = b.guard_.to<T>([pub](const T& m) { pub->publish(m); });
    }
    template <class TopicT, class Member>
    void faults(const TopicT& topic, Member member) {
      using T = typename TopicT::Type;
      auto pub = b.writer_for(topic);
      auto reports =
          attach_fault_reports(b.guard_.to<T>([pub](const T& m) { pub->publish(m); }), Node::kName, out.*member);
      b.announce_faults_ = [reports, pub, seen = uint64_t{0}]() mutable {
        const uint64_t matched = pub->counters().matched.load();
        const bool more = matched > seen;
        seen = matched;
        return more ? reports->announce_open() : 0;
      };
      b.fault_stats_ = [reports] { return reports->json(); };
      b.fault_reports_ = reports;
    }
  };
  template <class Node>
  struct PortBind : nodes::IgnoredPorts {  // inputs, tick, start-up, setters
    DdsBinder& b;
    Node& n;
    int pass;
    template <class TopicT, class H>
    void input(const TopicT& topic, H handler) {
      using T = typename TopicT::Type;
      if (pass != 1 || b.unbound_.count(topic.name)) return;
      Node* node = &n;
      GuardedNode* guard = &b.guard_;
      auto self = std::make_shared<std::atomic<dds::Subscriber<T>*>>(nullptr);
      auto sub = std::make_shared<dds::Subscriber<T>>(
          b.participant_, b.prefixed(topic), topic.qos, [node, guard, handler, self](const T& m) {
            guard->run([&] {
              dds::Subscriber<T>* s = self->load();
              nodes::call_input(*node, handler, m, s ? s->current_writer() : std::string(), mono_now());
            });
          });
      self->store(sub.get());
      b.readers_.push_back(sub);
      b.bound_.inputs.emplace_back(topic.name);
    }
    template <class F>
    void tick(F f) {
      if (pass != 1) return;
      Node* node = &n;
      b.period_ = n.tick_period();
      b.tick_ = [node, f](double t) { std::invoke(f, *node, t); };
      b.bound_.has_tick = true;
    }
    template <class F>
    void startup(F f) {
      if (pass != 0) return;
      b.guard_.run([&] { std::invoke(f, n, mono_now()); });
      b.bound_.has_startup = true;
    }
    template <class F>
    void parameter(const char* key, F f) {
      if (pass != 1) return;
      Node* node = &n;
      b.setters_[key] = [node, f](double v) { std::invoke(f, *node, v); };
      b.bound_.parameters.emplace_back(key);
    }
  };

  // Destroyed in reverse: the parameter services and the readers (which call into the node)
  // before the node, the node before the writers its outputs publish with.
  dds::Node& participant_;
  const std::string prefix_;
  /// The DDS binding of a declared port: under the prefix, but a fleet-wide topic as it is.
  template <class TopicT>
  std::string prefixed(const TopicT& topic) const {
    return topic.fleet_wide ? std::string(topic.name) : prefix_ + topic.name;
  }
  GuardedNode guard_;
  std::set<std::string> unbound_;
  std::map<std::string, std::shared_ptr<void>> writers_;
  std::map<std::string, std::function<uint64_t()>> matched_;
  std::shared_ptr<void> fault_reports_;  // a driver's DeviceWarnings, called by its node
  std::shared_ptr<void> node_;
  std::vector<std::shared_ptr<void>> readers_;
  std::function<void(double)> tick_;
  double period_ = 0;
  std::function<int()> announce_faults_;
  std::function<std::string()> fault_stats_;
  std::map<std::string, std::function<void(double)>> setters_;
  std::unique_ptr<dds::ParameterServer> parameters_;
  nodes::PortList bound_;
};

}  // namespace bilateral::app
