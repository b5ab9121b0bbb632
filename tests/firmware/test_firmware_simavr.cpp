// The real firmware ELF in a simulated ATmega328P (haptic_sim on libsimavr), driven over its
// UART through a pty: pattern timings and duties measured on the motor pins, the protocol's
// error handling, and the watchdog stop.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "child_process.hpp"

extern "C" {
#include "protocol.h"
}

using bilateral::test::ChildProcess;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

namespace {
struct Change {
  long ms;
  int d[4];
};

class Sim {
 public:
  explicit Sim(double duration_s)
      : pty_(temp_path("armband_pty")),
        trace_(temp_path("armband.csv")),
        proc_({HAPTIC_SIM, "--elf", FIRMWARE_ELF, "--pty", pty_, "--trace", trace_, "--duration",
               std::to_string(duration_s)},
              temp_path("haptic_sim.log")) {
    for (int k = 0; k < 200 && fd_ < 0; ++k) {
      std::this_thread::sleep_for(10ms);
      fd_ = ::open(pty_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    }
    if (fd_ >= 0) {
      termios t{};
      tcgetattr(fd_, &t);
      cfmakeraw(&t);
      tcsetattr(fd_, TCSANOW, &t);
    }
  }
  ~Sim() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  void send(uint8_t cmd, std::vector<uint8_t> payload) {
    uint8_t buf[32];
    const size_t n = proto_encode(cmd, payload.data(), static_cast<uint8_t>(payload.size()), buf);
    raw(std::vector<uint8_t>(buf, buf + n));
  }
  void raw(const std::vector<uint8_t>& bytes) {
    ASSERT_EQ(::write(fd_, bytes.data(), bytes.size()), (ssize_t)bytes.size());
  }
  // Reply frames received within the timeout, decoded.
  std::vector<std::vector<uint8_t>> replies(std::chrono::milliseconds wait) {
    std::this_thread::sleep_for(wait);
    uint8_t buf[256];
    ssize_t n;
    while ((n = ::read(fd_, buf, sizeof buf)) > 0) {
      for (ssize_t i = 0; i < n; ++i) {
        proto_frame f;
        if (proto_feed(&parser_, buf[i], 0, &f) == PROTO_GOT_FRAME) {
          std::vector<uint8_t> v{f.cmd};
          v.insert(v.end(), f.payload, f.payload + f.len);
          got_.push_back(v);
        }
      }
    }
    return got_;
  }
  int finish() { return proc_.wait(30); }
  std::vector<Change> trace() {
    std::ifstream in(trace_);
    std::string line;
    std::vector<Change> out;
    std::getline(in, line);
    while (std::getline(in, line)) {
      Change c{};
      if (std::sscanf(line.c_str(), "%ld,%d,%d,%d,%d", &c.ms, &c.d[0], &c.d[1], &c.d[2], &c.d[3]) == 5)
        out.push_back(c);
    }
    return out;
  }
  std::string log() const { return proc_.log(); }

 private:
  std::string pty_, trace_;
  ChildProcess proc_;
  int fd_ = -1;
  proto_parser parser_{};
  std::vector<std::vector<uint8_t>> got_;
};

// On-intervals [start, end) of one motor.
std::vector<std::pair<long, long>> on_intervals(const std::vector<Change>& tr, int motor) {
  std::vector<std::pair<long, long>> out;
  long start = -1;
  for (const auto& c : tr) {
    if (c.d[motor] > 0 && start < 0) start = c.ms;
    if (c.d[motor] == 0 && start >= 0) {
      out.push_back({start, c.ms});
      start = -1;
    }
  }
  return out;
}
}  // namespace

TEST(FirmwareSimavr, HandshakeAndPulsePatternTimingOnThePins) {
  Sim sim(3.0);
  ASSERT_TRUE(sim.ok()) << sim.log();
  sim.send(PROTO_HELLO, {PROTO_VERSION});
  sim.send(PROTO_START_PATTERN, {7, 1, 255});
  for (int k = 0; k < 6; ++k) {  // keep the watchdog fed through the 1 s pattern (a ping's pace, not a wait)
    std::this_thread::sleep_for(180ms);
    sim.send(PROTO_PING, {static_cast<uint8_t>(k)});
  }
  const auto r = sim.replies(300ms);
  ASSERT_GE(r.size(), 3u) << sim.log();
  EXPECT_EQ(r[0], (std::vector<uint8_t>{PROTO_VERSION_REPLY, PROTO_VERSION, 1, 1}));
  EXPECT_EQ(r[1], (std::vector<uint8_t>{0x82, 7}));
  bool done = false;
  for (const auto& f : r) done = done || f == std::vector<uint8_t>{PROTO_DONE, 1};
  EXPECT_TRUE(done) << "DONE after the pattern";
  EXPECT_EQ(sim.finish(), 0) << sim.log();
  const auto tr = sim.trace();
  for (int m = 0; m < 4; ++m) {
    const auto on = on_intervals(tr, m);
    ASSERT_EQ(on.size(), 5u) << "motor " << m;
    for (std::size_t k = 0; k < on.size(); ++k) {
      EXPECT_NEAR(on[k].second - on[k].first, 150, 2) << "motor " << m << " pulse " << k << " on";
      if (k + 1 < on.size()) {
        EXPECT_NEAR(on[k + 1].first - on[k].second, 50, 2) << "motor " << m << " pulse " << k << " off";
      }
    }
  }
  for (const auto& c : tr) {
    for (int m = 0; m < 4; ++m) EXPECT_TRUE(c.d[m] == 0 || c.d[m] == 255) << "pattern 1 is full on / off";
  }
}

TEST(FirmwareSimavr, WaveTravelsAroundTheArmWithHardwarePwm) {
  Sim sim(2.5);
  ASSERT_TRUE(sim.ok()) << sim.log();
  sim.send(PROTO_START_PATTERN, {1, 2, 255});
  for (int k = 0; k < 6; ++k) {  // the pings' pace (the firmware's watchdog), not a wait
    std::this_thread::sleep_for(180ms);
    sim.send(PROTO_PING, {static_cast<uint8_t>(k)});
  }
  sim.replies(100ms);
  EXPECT_EQ(sim.finish(), 0) << sim.log();
  const auto tr = sim.trace();
  long first_on[4] = {-1, -1, -1, -1}, peak_ms[4] = {0, 0, 0, 0};
  int peak[4] = {0, 0, 0, 0};
  bool intermediate = false;
  for (const auto& c : tr) {
    for (int m = 0; m < 4; ++m) {
      if (c.d[m] > 0 && first_on[m] < 0) first_on[m] = c.ms;
      if (c.d[m] > peak[m]) {
        peak[m] = c.d[m];
        peak_ms[m] = c.ms;
      }
      intermediate = intermediate || (c.d[m] > 0 && c.d[m] < 255);
    }
  }
  EXPECT_TRUE(intermediate) << "a sine needs PWM duties between off and on";
  ASSERT_GE(first_on[0], 0);
  // The half sine has 32 steps of 333/32 = 10.4 ms: the first non-zero duty comes 11 ms after a
  // motor's start, the top (duty 254/255) at step 15, 157 ms after it.
  for (int m = 0; m < 4; ++m) {
    EXPECT_GE(peak[m], 250) << "motor " << m;
    EXPECT_NEAR(first_on[m] - first_on[0], 222 * m, 3) << "motor " << m << " starts 222 ms after the previous one";
    EXPECT_NEAR(peak_ms[m] - (first_on[m] - 11), 157, 3) << "motor " << m << " peaks mid-third";
  }
  const auto& last = tr.back();
  for (int m = 0; m < 4; ++m) EXPECT_EQ(last.d[m], 0) << "all off after the wave";
}

TEST(FirmwareSimavr, BadChecksumUnknownCommandAndTruncatedFrameAreNacked) {
  Sim sim(2.0);
  ASSERT_TRUE(sim.ok()) << sim.log();
  uint8_t buf[16];
  const uint8_t seq = 3;
  const size_t n = proto_encode(PROTO_STOP, &seq, 1, buf);
  buf[n - 1] ^= 0xFF;
  sim.raw(std::vector<uint8_t>(buf, buf + n));
  sim.send(0x55, {1});
  sim.raw({0x7E, 0x04, 0x02, 0x01});  // START cut short
  const auto r = sim.replies(400ms);
  ASSERT_EQ(r.size(), 3u) << sim.log();
  EXPECT_EQ(r[0], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_CHECKSUM, 0}));
  EXPECT_EQ(r[1], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_UNKNOWN_COMMAND, 0x55}));
  EXPECT_EQ(r[2], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_TRUNCATED, 0}));
  sim.send(PROTO_PING, {4});
  EXPECT_EQ(sim.replies(200ms).back(), (std::vector<uint8_t>{0x84, 4})) << "recovered";
  EXPECT_EQ(sim.finish(), 0);
  for (const auto& c : sim.trace())
    for (int m = 0; m < 4; ++m) EXPECT_EQ(c.d[m], 0) << "nothing vibrated";
}

TEST(FirmwareSimavr, WatchdogStopsTheMotorsWhenTheHostGoesSilent) {
  Sim sim(2.0);
  ASSERT_TRUE(sim.ok()) << sim.log();
  sim.send(PROTO_START_PATTERN, {1, 2, 255});  // a 1 s wave, then silence
  sim.replies(100ms);
  EXPECT_EQ(sim.finish(), 0);
  const auto tr = sim.trace();
  long first_on = -1, last_off = -1;
  int motor3_peak = 0;
  for (const auto& c : tr) {
    if (first_on < 0 && c.d[0] > 0) first_on = c.ms;
    if (first_on >= 0 && c.d[0] == 0 && c.d[1] == 0 && c.d[2] == 0 && c.d[3] == 0) last_off = c.ms;
    motor3_peak = std::max(motor3_peak, c.d[3]);
  }
  ASSERT_GE(first_on, 0);
  // first_on is 11 ms after the START frame (the sine's first step): the stop 0.5 s after the
  // frame is 489 ms after it.
  EXPECT_NEAR(last_off - first_on, 500 - 11, 4) << "stopped 0.5 s after the last frame";
  EXPECT_EQ(motor3_peak, 0) << "the last motor (from 666 ms) never ran";
}
