#include "bilateral_dds/shutdown.hpp"

#include <atomic>
#include <csignal>
#include <thread>

namespace bilateral::dds {
namespace {
std::atomic<bool> g_shutdown{false};
extern "C" void on_signal(int) { g_shutdown.store(true); }
}  // namespace

void install_shutdown_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool shutdown_requested() { return g_shutdown.load(); }
void request_shutdown() { g_shutdown.store(true); }

bool wait_for_shutdown(std::chrono::milliseconds timeout) {
  // Short sleeps keep signal latency low without needing a self-pipe.
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!g_shutdown.load() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return g_shutdown.load();
}

}  // namespace bilateral::dds
