// A stream's freshness, with injected time: every watchdog of the system (the selector's state
// loss, the controller's stale setpoint or state, the simulator's command timeout, the drivers'
// silent devices) is one of these. feed() on each sample, check() periodically; each reports
// the edges (lost once, back once) so callers warn exactly once per loss.
#pragma once

namespace bilateral::core {

class StreamWatchdog {
 public:
  enum class Edge { None, Lost, Back };
  /// timeout_s > 0. With armed_at >= 0 a stream that never starts counts as lost timeout_s
  /// after armed_at (a driver waiting for its device); otherwise only after a first sample.
  explicit StreamWatchdog(double timeout_s, double armed_at = -1);
  /// A sample at t; Back when it ends a loss.
  Edge feed(double t);
  /// Lost the first time the stream is older than the timeout at t (again only after Back).
  Edge check(double t);
  /// A sample no older than the timeout at t.
  bool fresh(double t) const;
  bool lost() const { return lost_; }
  bool seen() const { return seen_; }
  double last() const { return last_; }
  double timeout() const { return timeout_; }

 private:
  double timeout_;
  double last_;
  bool seen_ = false, armed_ = false, lost_ = false;
};

}  // namespace bilateral::core
