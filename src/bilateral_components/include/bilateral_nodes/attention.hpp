// One supervisor's attention over a fleet (operator_sim --fleet): at most one UAV is served at a
// time, the others wait in the order they first asked. Each UAV's OperatorSimNode asks while it
// has something to do (a target to select and see taken up, a help cue to answer, r_s to raise
// again) and lets go when it has nothing; only the UAV served acts and streams the operator's
// hand and Myo. Thread-safe: the nodes run under their own binders' locks.
#pragma once
#include <deque>
#include <mutex>

namespace bilateral::nodes {

class Attention {
 public:
  /// uav asks (again) to be served; true while it is the one served.
  bool request(int uav) {
    std::lock_guard<std::mutex> l(m_);
    bool queued = false;
    for (int u : queue_) queued = queued || u == uav;
    if (!queued) queue_.push_back(uav);
    return queue_.front() == uav;
  }
  /// uav needs nothing now: it leaves the queue, and the next one is served.
  void release(int uav) {
    std::lock_guard<std::mutex> l(m_);
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      if (*it != uav) continue;
      if (it == queue_.begin()) ++handovers_;
      queue_.erase(it);
      return;
    }
  }
  /// The UAV served now, -1 when nobody asks.
  int served() const {
    std::lock_guard<std::mutex> l(m_);
    return queue_.empty() ? -1 : queue_.front();
  }
  /// How many times a served UAV let go (each service that ended).
  int handovers() const {
    std::lock_guard<std::mutex> l(m_);
    return handovers_;
  }

 private:
  mutable std::mutex m_;
  std::deque<int> queue_;
  int handovers_ = 0;
};

}  // namespace bilateral::nodes
