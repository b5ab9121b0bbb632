// Waiting on a condition with a deadline, instead of a fixed sleep: polls every 20 ms.
#pragma once
#include <chrono>
#include <functional>
#include <thread>

namespace bilateral::test {

/// True as soon as cond() holds; false when timeout_s passed without it.
inline bool wait_until(const std::function<bool()>& cond, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!cond()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

inline bool wait_until(const std::function<bool()>& cond, std::chrono::milliseconds timeout) {
  return wait_until(cond, std::chrono::duration<double>(timeout).count());
}

}  // namespace bilateral::test
