// Drops out-of-order and duplicate datagrams of a numbered stream (NatNet frame numbers, MVN
// sample counters, navdata sequence numbers). A number at or below the last accepted one is
// stale, unless it lies more than `restart_window` below it: then the source has restarted
// (Motive, MVN Studio or the drone rebooted and counts from 0 again) and the stream is
// accepted from there. A driver also calls forget() when the device has gone silent (it may
// come back counting from anywhere). Pure: no sockets, no clock.
#pragma once
#include <cstdint>

namespace bilateral::protocols {

class SequenceFilter {
 public:
  explicit SequenceFilter(int64_t restart_window = 1000) : window_(restart_window) {}

  enum class Verdict { Fresh, Stale, Restarted };
  Verdict check(int64_t number) {
    if (!have_) {
      have_ = true;
      last_ = number;
      return Verdict::Fresh;
    }
    if (number > last_) {
      last_ = number;
      return Verdict::Fresh;
    }
    if (last_ - number > window_) {
      last_ = number;
      ++restarts_;
      return Verdict::Restarted;
    }
    ++stale_;
    return Verdict::Stale;
  }
  /// The next number is accepted whatever it is (after a silence: the source may have restarted).
  void forget() { have_ = false; }
  uint64_t stale() const { return stale_; }
  uint64_t restarts() const { return restarts_; }
  int64_t last() const { return last_; }

 private:
  int64_t window_;
  bool have_ = false;
  int64_t last_ = 0;
  uint64_t stale_ = 0, restarts_ = 0;
};

}  // namespace bilateral::protocols
