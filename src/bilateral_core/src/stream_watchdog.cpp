#include "bilateral_core/stream_watchdog.hpp"

#include <string>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

StreamWatchdog::StreamWatchdog(double timeout_s, double armed_at)
    : timeout_(timeout_s), last_(armed_at), armed_(armed_at >= 0) {
  if (!(timeout_s > 0)) throw ParameterError("timeout", "must be positive, got " + std::to_string(timeout_s));
}

StreamWatchdog::Edge StreamWatchdog::feed(double t) {
  last_ = t;
  seen_ = true;
  if (!lost_) return Edge::None;
  lost_ = false;
  return Edge::Back;
}

StreamWatchdog::Edge StreamWatchdog::check(double t) {
  if (lost_ || !(seen_ || armed_) || t - last_ <= timeout_) return Edge::None;
  lost_ = true;
  return Edge::Lost;
}

bool StreamWatchdog::fresh(double t) const { return seen_ && t - last_ <= timeout_; }

}  // namespace bilateral::core
