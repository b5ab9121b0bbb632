// Minimal leveled logging to stderr, prefixed with the component name, shared by every executable.
#pragma once
#include <sstream>
#include <string>

namespace bilateral::dds {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3 };

void set_log_identity(const std::string& component);
/// Later set_log_identity calls change nothing (several components in one process).
void lock_log_identity();
void set_log_level(LogLevel level);
void log_line(LogLevel level, const std::string& text);
/// False when lines of this level are filtered out (the macros then format nothing).
bool log_enabled(LogLevel level);

}  // namespace bilateral::dds

#define BILATERAL_LOG(level, expr)                              \
  do {                                                          \
    if (!::bilateral::dds::log_enabled(level)) break;           \
    std::ostringstream bilateral_log_os_;                       \
    bilateral_log_os_ << expr;                                  \
    ::bilateral::dds::log_line(level, bilateral_log_os_.str()); \
  } while (0)
#define LOG_INFO(expr) BILATERAL_LOG(::bilateral::dds::LogLevel::Info, expr)
#define LOG_WARN(expr) BILATERAL_LOG(::bilateral::dds::LogLevel::Warn, expr)
#define LOG_ERROR(expr) BILATERAL_LOG(::bilateral::dds::LogLevel::Error, expr)
#define LOG_DEBUG(expr) BILATERAL_LOG(::bilateral::dds::LogLevel::Debug, expr)
