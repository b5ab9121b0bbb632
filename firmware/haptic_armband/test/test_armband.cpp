// The armband's plain-C core on the host: the thesis's two patterns with their timings and
// duties, the framed protocol (handshake, ACKs, bad checksum, unknown command, bad length,
// truncated frame), serial input handled while a pattern plays, and the watchdog stop.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

extern "C" {
#include "armband.h"
}

namespace {
struct Link {
  std::vector<std::vector<uint8_t>> replies;  // decoded frames from the armband
  proto_parser parser;
  Link() { proto_parser_init(&parser); }
};
void on_send(const uint8_t* bytes, size_t n, void* user) {
  auto* l = static_cast<Link*>(user);
  for (size_t i = 0; i < n; ++i) {
    proto_frame f;
    if (proto_feed(&l->parser, bytes[i], 0, &f) == PROTO_GOT_FRAME) {
      std::vector<uint8_t> v{f.cmd};
      v.insert(v.end(), f.payload, f.payload + f.len);
      l->replies.push_back(v);
    }
  }
}
void send(armband& a, uint8_t cmd, std::vector<uint8_t> payload, uint32_t t) {
  uint8_t buf[32];
  const size_t n = proto_encode(cmd, payload.data(), static_cast<uint8_t>(payload.size()), buf);
  for (size_t i = 0; i < n; ++i) armband_rx(&a, buf[i], t);
}
}  // namespace

TEST(PatternEngine, PulseIs150OnAnd50OffFiveTimes) {
  pe_state s;
  pe_init(&s);
  ASSERT_TRUE(pe_start(&s, PE_PATTERN_PULSE, 200, 1000));
  uint8_t d[4];
  int on_ms = 0, edges = 0;
  bool was_on = false;
  for (uint32_t t = 1000; t < 2100; ++t) {
    pe_update(&s, t, d);
    const bool on = d[0] != 0;
    for (int k = 1; k < 4; ++k) EXPECT_EQ(d[k], d[0]) << "all motors together";
    if (on) {
      EXPECT_EQ(d[0], 200);
      ++on_ms;
    }
    if (on && !was_on) ++edges;
    was_on = on;
  }
  EXPECT_EQ(on_ms, 5 * 150);
  EXPECT_EQ(edges, 5);
  EXPECT_FALSE(s.active) << "over after 1 s";
  EXPECT_EQ(pe_duration_ms(PE_PATTERN_PULSE), 1000u);
}

TEST(PatternEngine, WaveTravelsAroundTheArmInOneSecond) {
  pe_state s;
  pe_init(&s);
  ASSERT_TRUE(pe_start(&s, PE_PATTERN_WAVE, 255, 0));
  uint8_t d[4];
  uint32_t peak_t[4] = {0, 0, 0, 0};
  uint8_t peak[4] = {0, 0, 0, 0};
  for (uint32_t t = 0; t < 1000; ++t) {
    pe_update(&s, t, d);
    for (int k = 0; k < 4; ++k)
      if (d[k] > peak[k]) {
        peak[k] = d[k];
        peak_t[k] = t;
      }
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(peak[k], 255) << "motor " << k;
    EXPECT_NEAR(peak_t[k], k * 222 + 166, 12) << "motor " << k << " peaks in the middle of its third";
  }
  pe_update(&s, 1000, d);
  EXPECT_FALSE(s.active);
  EXPECT_FALSE(pe_start(&s, 7, 255, 0)) << "unknown pattern";
}

TEST(PatternEngine, AFleetsCueTapsItsUavsNumberBeforeThePattern) {
  pe_state s;
  pe_init(&s);
  ASSERT_TRUE(pe_start_identified(&s, PE_PATTERN_PULSE, 200, 3, 1000));
  uint8_t d[4];
  std::vector<std::pair<uint32_t, uint32_t>> on;  // [start, end) of each burst, relative to the start
  bool was_on = false;
  uint32_t last = 0;
  for (uint32_t t = 1000; t < 4000; ++t) {
    if (!pe_update(&s, t, d)) break;
    last = t - 1000;
    const bool now_on = d[0] != 0;
    for (int k = 1; k < 4; ++k) EXPECT_EQ(d[k], d[0]) << "all motors together";
    if (now_on && !was_on) on.push_back({t - 1000, 0});
    if (!now_on && was_on) on.back().second = t - 1000;
    was_on = now_on;
  }
  if (was_on) on.back().second = last + 1;
  // Three taps of 80 ms every 200 ms, a 300 ms pause, then the pulse: five times 150 ms.
  ASSERT_EQ(on.size(), 8u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(on[k], (std::pair<uint32_t, uint32_t>{200u * k, 200u * k + 80}));
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(on[3 + k], (std::pair<uint32_t, uint32_t>{900u + 200 * k, 900u + 200 * k + 150}));
  EXPECT_EQ(last + 1, pe_identity_ms(3) + pe_duration_ms(PE_PATTERN_PULSE));
  EXPECT_EQ(pe_identity_ms(PE_IDENTITY_MAX) + pe_duration_ms(PE_PATTERN_WAVE), 2900u)
      << "eight UAVs fit between a help request's cues (3 s)";
  EXPECT_FALSE(pe_start_identified(&s, PE_PATTERN_PULSE, 200, PE_IDENTITY_MAX + 1, 0));
}

TEST(Protocol, Crc8AndEncodeMatchTheDocumentedFrame) {
  EXPECT_EQ(proto_crc8(reinterpret_cast<const uint8_t*>("123456789"), 9), 0xF4) << "CRC-8 check value";
  uint8_t buf[8];
  const uint8_t payload[3] = {7, PE_PATTERN_WAVE, 255};
  ASSERT_EQ(proto_encode(PROTO_START_PATTERN, payload, 3, buf), 7u);
  EXPECT_EQ(buf[0], 0x7E);
  EXPECT_EQ(buf[1], 4);
  EXPECT_EQ(buf[2], 0x02);
  EXPECT_EQ(buf[6], proto_crc8(buf + 1, 5));
}

TEST(Armband, HandshakeStartAckAndDone) {
  Link l;
  armband a;
  armband_init(&a, on_send, &l, 0);
  send(a, PROTO_HELLO, {1}, 10);
  ASSERT_EQ(l.replies.size(), 1u);
  EXPECT_EQ(l.replies[0],
            (std::vector<uint8_t>{PROTO_VERSION_REPLY, PROTO_VERSION, ARMBAND_FW_MAJOR, ARMBAND_FW_MINOR}));
  send(a, PROTO_START_PATTERN, {42, PE_PATTERN_PULSE, 255}, 20);
  ASSERT_EQ(l.replies.size(), 2u);
  EXPECT_EQ(l.replies[1], (std::vector<uint8_t>{0x82, 42}));
  EXPECT_EQ(a.engine.identity, 0) << "a version 1 START: no identity";
  uint8_t d[4];
  for (uint32_t t = 20; t <= 1030; t += 2) {
    if (t % 200 == 0) send(a, PROTO_PING, {static_cast<uint8_t>(t / 200)}, t);  // the host stays alive
    armband_tick(&a, t, d);
  }
  ASSERT_GE(l.replies.size(), 4u);
  EXPECT_EQ(l.replies.back(), (std::vector<uint8_t>{PROTO_DONE, PE_PATTERN_PULSE}));
}

TEST(Armband, BadFramesGetNacksAndAreDropped) {
  Link l;
  armband a;
  armband_init(&a, on_send, &l, 0);
  uint8_t buf[8];
  const uint8_t seq = 1;
  size_t n = proto_encode(PROTO_STOP, &seq, 1, buf);
  buf[n - 1] ^= 0x55;  // corrupt the checksum
  for (size_t i = 0; i < n; ++i) armband_rx(&a, buf[i], 5);
  send(a, 0x33, {1}, 6);                                                                  // unknown command
  send(a, PROTO_START_PATTERN, {1, 9, 255}, 7);                                           // unknown pattern
  send(a, PROTO_START_PATTERN, {1}, 8);                                                   // wrong length
  send(a, PROTO_START_PATTERN, {1, 1, 255, 9}, 8);                                        // UAV 9: too many taps
  for (uint8_t b : {uint8_t{0x7E}, uint8_t{0x05}, uint8_t{0x02}}) armband_rx(&a, b, 10);  // truncated
  uint8_t d[4];
  armband_tick(&a, 30, d);
  EXPECT_EQ(l.replies.size(), 5u) << "not yet timed out";
  armband_tick(&a, 61, d);
  ASSERT_EQ(l.replies.size(), 6u);
  EXPECT_EQ(l.replies[0], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_CHECKSUM, 0}));
  EXPECT_EQ(l.replies[1], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_UNKNOWN_COMMAND, 0x33}));
  EXPECT_EQ(l.replies[2], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_ARGUMENT, PROTO_START_PATTERN}));
  EXPECT_EQ(l.replies[3], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_LENGTH, PROTO_START_PATTERN}));
  EXPECT_EQ(l.replies[4], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_ARGUMENT, PROTO_START_PATTERN}));
  EXPECT_EQ(l.replies[5], (std::vector<uint8_t>{PROTO_NACK, PROTO_ERR_TRUNCATED, 0}));
  EXPECT_FALSE(a.engine.active);
  send(a, PROTO_PING, {9}, 70);  // the parser recovered
  EXPECT_EQ(l.replies.back(), (std::vector<uint8_t>{0x84, 9}));
}

TEST(Armband, SerialInputIsHandledWhileAPatternPlays) {
  Link l;
  armband a;
  armband_init(&a, on_send, &l, 0);
  send(a, PROTO_START_PATTERN, {1, PE_PATTERN_WAVE, 255}, 0);
  uint8_t d[4];
  armband_tick(&a, 300, d);
  EXPECT_GT(d[1], 0) << "wave playing";
  send(a, PROTO_STOP, {2}, 302);  // mid-pattern: answered at once, motors off
  EXPECT_EQ(l.replies.back(), (std::vector<uint8_t>{0x83, 2}));
  armband_tick(&a, 304, d);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d[k], 0);
}

TEST(Armband, WatchdogStopsTheMotorsWhenTheHostGoesSilent) {
  Link l;
  armband a;
  armband_init(&a, on_send, &l, 0);
  send(a, PROTO_START_PATTERN, {1, PE_PATTERN_PULSE, 255}, 0);
  // The 1 s pulse outlives the 0.5 s watchdog: with the host silent it is cut short.
  uint8_t d[4];
  bool stopped = false;
  uint32_t stop_t = 0;
  for (uint32_t t = 0; t < 3000; t += 2) {
    armband_tick(&a, t, d);
    if (!stopped && t > 0 && !a.engine.active) {
      stopped = true;
      stop_t = t;
    }
  }
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stop_t, PROTO_WATCHDOG_MS) << "stopped by the watchdog, 0.5 s after the last frame";
  EXPECT_LT(stop_t, pe_duration_ms(PE_PATTERN_PULSE)) << "before the pattern would have ended";
  EXPECT_FALSE(a.host_alive);
}
