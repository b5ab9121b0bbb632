#include "bilateral_dds/shutdown.hpp"

#include <execinfo.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <thread>

namespace bilateral::dds {
namespace {
std::atomic<bool> g_shutdown{false};
extern "C" void on_signal(int) { g_shutdown.store(true); }

void write_text(const char* text) {
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    default:
      return "SIGABRT";
  }
}

// Only async-signal-safe calls: write(2), prctl(2) (the thread's name: threads inherit it from the
// thread that created them, so a Fast DDS thread carries its component's name in
// bilateral_container), and backtrace_symbols_fd (its library was loaded at installation).
extern "C" void on_fatal_signal(int sig) {
  char name[17] = {0};
  prctl(PR_GET_NAME, name, 0, 0, 0);
  write_text("fatal signal ");
  write_text(signal_name(sig));
  write_text(" in thread '");
  write_text(name);
  write_text("'; backtrace:\n");
  void* frames[64];
  backtrace_symbols_fd(frames, backtrace(frames, 64), STDERR_FILENO);
  signal(sig, SIG_DFL);  // the default action (core dump, status 128 + sig) follows
  raise(sig);
}
}  // namespace

void install_crash_report() {
  void* warm[1];
  backtrace(warm, 1);  // loads libgcc now: not inside the handler
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
}

void name_this_thread(const std::string& name) { prctl(PR_SET_NAME, name.substr(0, 15).c_str(), 0, 0, 0); }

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
