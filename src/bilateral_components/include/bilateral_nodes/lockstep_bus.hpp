// An in-memory stand-in for DDS in simulated time: the node classes publish on named topics and
// every subscriber of a topic receives the message one hop latency later; periodic ticks run on
// the same clock. Events of the same instant run in the order they were scheduled, so a run is
// deterministic. What the bus does not model: lost best-effort samples, history depth (every
// sample is delivered), reader-side deadline/liveliness events.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <queue>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

#include "bilateral_nodes/node_io.hpp"

namespace bilateral::nodes {

class LockstepBus {
 public:
  explicit LockstepBus(double hop_latency_s) : latency_(hop_latency_s) {}

  /// A topic of the contract (anything with a Type and a name, e.g. bilateral_dds/topics.hpp's
  /// descriptors): the name and the message type come from one declaration, as on DDS.
  template <class TopicT>
  Output<typename TopicT::Type> publisher(const TopicT& topic) {
    return publisher<typename TopicT::Type>(std::string(topic.name));
  }
  template <class TopicT>
  void subscribe(const TopicT& topic, std::function<void(const typename TopicT::Type&, double)> f) {
    subscribe<typename TopicT::Type>(std::string(topic.name), std::move(f));
  }

  template <class T>
  Output<T> publisher(const std::string& topic) {
    Topic& tp = topic_of<T>(topic);
    return [this, &tp](const T& m) {
      auto copy = std::make_shared<T>(m);
      schedule(now_ + latency_, [&tp, copy](double t) {
        for (const auto& f : tp.subscribers) f(copy.get(), t);
      });
    };
  }
  template <class T>
  void subscribe(const std::string& topic, std::function<void(const T&, double)> f) {
    topic_of<T>(topic).subscribers.push_back(
        [f = std::move(f)](const void* m, double t) { f(*static_cast<const T*>(m), t); });
  }
  /// tick(t) at phase, phase + period, ...
  void every(double period, double phase, std::function<void(double)> tick);
  /// Runs the events in time order until stop() holds after an event or the time passes t_end.
  void run_until(double t_end, const std::function<bool()>& stop);
  double now() const { return now_; }
  uint64_t delivered() const { return events_; }

 private:
  struct Topic {
    std::type_index type = typeid(void);
    std::vector<std::function<void(const void*, double)>> subscribers;
  };
  struct Event {
    double t;
    uint64_t seq;
    std::function<void(double)> run;
  };
  struct Later {
    bool operator()(const Event& a, const Event& b) const { return a.t > b.t || (a.t == b.t && a.seq > b.seq); }
  };
  template <class T>
  Topic& topic_of(const std::string& name) {
    Topic& tp = topics_[name];
    if (tp.type == typeid(void)) tp.type = typeid(T);
    if (tp.type != typeid(T)) throw std::logic_error("lockstep bus: topic " + name + " used with two types");
    return tp;
  }
  struct Periodic {
    double period, phase;
    std::function<void(double)> tick;
  };
  void schedule(double t, std::function<void(double)> run) { queue_.push({t, seq_++, std::move(run)}); }
  void schedule_tick(Periodic* p, int64_t k);

  double latency_;
  double now_ = 0;
  uint64_t seq_ = 0, events_ = 0;
  std::map<std::string, Topic> topics_;
  std::priority_queue<Event, std::vector<Event>, Later> queue_;
  std::vector<std::unique_ptr<Periodic>> periodics_;
};

}  // namespace bilateral::nodes
