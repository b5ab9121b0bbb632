// How a shell calls its node: one lock around every input and tick, and the node's outputs
// published after the lock is released. Publishing under the lock would deadlock when several
// components share a process (bilateral_container): Fast DDS delivers intra-process in the
// writer's thread, so a publish can call straight back into this shell's own subscriber.
#pragma once
#include <functional>
#include <mutex>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_nodes/node_io.hpp"

namespace bilateral::app {

class GuardedNode {
 public:
  /// An Output that queues the message for send() (a publish) after the current call.
  template <class T>
  nodes::Output<T> to(std::function<void(const T&)> send) {
    return [this, send = std::move(send)](const T& m) {
      std::lock_guard<std::mutex> l(queue_mutex_);
      queue_.push_back([send, m] { send(m); });
    };
  }
  /// Runs f (a node call) under the node's lock, then publishes what it produced.
  template <class F>
  void run(F&& f) {
    {
      std::lock_guard<std::mutex> l(node_mutex_);
      f();
    }
    flush();
  }
  /// The node's lock, for shells that read the node's state (e.g. for devices).
  std::mutex& mutex() { return node_mutex_; }
  void flush() {
    std::vector<std::function<void()>> q;
    {
      std::lock_guard<std::mutex> l(queue_mutex_);
      q.swap(queue_);
    }
    for (auto& send : q) send();
  }

 private:
  std::mutex node_mutex_, queue_mutex_;
  std::vector<std::function<void()>> queue_;
};

}  // namespace bilateral::app
