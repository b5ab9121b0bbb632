// Drops out-of-order and duplicate datagrams of a numbered stream (NatNet frame numbers, MVN
// sample counters, navdata sequence numbers). A number at or below the last accepted one is
// stale, unless the source has restarted (Motive, MVN Studio or the drone rebooted and counts
// from 0 again), which shows in one of two ways: a number more than `restart_window` below the
// last, or `restart_run` stale numbers in a row that each count up from the one before (a new
// stream counting from anywhere below; reordering and duplicates give isolated stale numbers,
// not a rising run). The stream is then accepted from there. At MVN's 60 Hz a restart costs 3
// samples (50 ms), whatever the first stream's length. A driver also calls forget() when the
// device has gone silent (it may come back counting from anywhere). Pure: no sockets, no clock.
#pragma once
#include <cstdint>

namespace bilateral::protocols {

class SequenceFilter {
 public:
  explicit SequenceFilter(int64_t restart_window = 1000, int restart_run = 3)
      : window_(restart_window), run_needed_(restart_run) {}

  enum class Verdict { Fresh, Stale, Restarted };
  Verdict check(int64_t number) {
    if (!have_) {
      have_ = true;
      last_ = number;
      return Verdict::Fresh;
    }
    if (number > last_) {
      last_ = number;
      run_ = 0;
      return Verdict::Fresh;
    }
    run_ = (run_ > 0 && number > run_last_) ? run_ + 1 : 1;
    run_last_ = number;
    if (last_ - number > window_ || run_ >= run_needed_) {
      last_ = number;
      run_ = 0;
      ++restarts_;
      return Verdict::Restarted;
    }
    ++stale_;
    return Verdict::Stale;
  }
  /// The next number is accepted whatever it is (after a silence: the source may have restarted).
  void forget() {
    have_ = false;
    run_ = 0;
  }
  uint64_t stale() const { return stale_; }
  uint64_t restarts() const { return restarts_; }
  int64_t last() const { return last_; }

 private:
  int64_t window_;
  int run_needed_;
  int run_ = 0;           // stale numbers in a row, each above the one before
  int64_t run_last_ = 0;  // the last of them
  bool have_ = false;
  int64_t last_ = 0;
  uint64_t stale_ = 0, restarts_ = 0;
};

}  // namespace bilateral::protocols
