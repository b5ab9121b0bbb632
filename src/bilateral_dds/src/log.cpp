#include "bilateral_dds/log.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace bilateral::dds {
namespace {
std::mutex g_mutex;
std::string g_identity = "bilateral";
bool g_identity_locked = false;
std::atomic<int> g_level{[] {
  const char* env = std::getenv("BILATERAL_LOG_LEVEL");
  if (env == nullptr) return static_cast<int>(LogLevel::Info);
  const std::string v(env);
  if (v == "debug") return 0;
  if (v == "warn") return 2;
  if (v == "error") return 3;
  return 1;
}()};
const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Error:
      return "error";
  }
  return "?";
}
}  // namespace

void set_log_identity(const std::string& component) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_identity_locked) g_identity = component;
}

void lock_log_identity() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_identity_locked = true;
}

void set_log_level(LogLevel level) { g_level = static_cast<int>(level); }

bool log_enabled(LogLevel level) { return static_cast<int>(level) >= g_level; }

void log_line(LogLevel level, const std::string& text) {
  if (static_cast<int>(level) < g_level) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "[%s] %s: %s\n", g_identity.c_str(), level_name(level), text.c_str());
}

}  // namespace bilateral::dds
