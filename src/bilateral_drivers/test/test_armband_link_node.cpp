// ArmbandLinkNode without a serial port, DDS or a clock, against two references it did not write:
// frames written here by hand from the protocol's definition (firmware/haptic_armband/common/
// protocol.h: 0x7E LEN CMD PAYLOAD CRC8, CRC-8 polynomial 0x07, init 0, over LEN CMD PAYLOAD),
// and the armband's own firmware logic (armband.c, the code the AVR runs), wired byte for byte to
// the node as the serial line would.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bilateral_drivers/armband_link_node.hpp"
#include "fault_recorder.hpp"

extern "C" {
#include "armband.h"
}

namespace drv = bilateral::drivers;
using bilateral::protocols::DeviceFault;

namespace {

using Bytes = std::vector<uint8_t>;
// Hand-computed frames (LEN CMD PAYLOAD, CRC-8/0x07 of those bytes):
const Bytes kHello = {0x7E, 0x02, 0x01, 0x02, 0xCD};                 // HELLO, host version 2
const Bytes kVersion1 = {0x7E, 0x04, 0x81, 0x01, 0x01, 0x00, 0xD6};  // VERSION 1, firmware 1.0 (no identity)
const Bytes kVersion2 = {0x7E, 0x04, 0x81, 0x02, 0x01, 0x01, 0x6C};  // VERSION 2, firmware 1.1
const Bytes kVersion3 = {0x7E, 0x04, 0x81, 0x03, 0x01, 0x01, 0x07};  // VERSION 3 (not ours)
// START seq 1, pulse at 200: with UAV 2's identity, and without (a version 1 START)
const Bytes kStartPulseUav2 = {0x7E, 0x05, 0x02, 0x01, 0x01, 0xC8, 0x02, 0x7F};
const Bytes kStartPulse = {0x7E, 0x04, 0x02, 0x01, 0x01, 0xC8, 0xAB};
const Bytes kAckStart5 = {0x7E, 0x02, 0x82, 0x05, 0x51};           // ACK of START seq 5
const Bytes kNackUnknown9 = {0x7E, 0x03, 0xE0, 0x02, 0x09, 0xE1};  // NACK: unknown command 0x09

bilateral_msgs::msg::HapticCue cue(uint8_t pattern, uint32_t number = 1) {
  bilateral_msgs::msg::HapticCue c;
  c.pattern(pattern);
  c.intensity(200);
  c.cue_number(number);
  return c;
}

struct Line {  // what the host wrote; whether writes succeed
  Bytes written;
  bool ok = true;
  drv::test::FaultRecorder faults;  // every loss with its reason, and every return
};

drv::ArmbandLinkNode make(Line& line, double t0 = 0) {
  return drv::ArmbandLinkNode({"/dev/ttyACM0"},
                              {[&line](const uint8_t* b, std::size_t n) {
                                 if (!line.ok) return false;
                                 line.written.insert(line.written.end(), b, b + n);
                                 return true;
                               },
                               line.faults.outputs()},
                              t0);
}

}  // namespace

TEST(ArmbandLinkNode, SaysHelloAsTheProtocolDefinesItAndConnectsOnTheVersionReply) {
  Line line;
  auto node = make(line);
  ASSERT_TRUE(node.wants_open(0));
  node.on_opened(0);
  EXPECT_EQ(line.written, kHello);
  EXPECT_FALSE(node.connected());
  node.on_bytes(kVersion2.data(), kVersion2.size(), 0.01);
  EXPECT_TRUE(node.connected());
  node.on_bytes(kAckStart5.data(), kAckStart5.size(), 0.02);
  node.on_bytes(kNackUnknown9.data(), kNackUnknown9.size(), 0.03);
  EXPECT_EQ(node.counters().acks, 1u);
  EXPECT_EQ(node.counters().nacks, 1u);
  EXPECT_TRUE(line.faults.all.empty());
}

TEST(ArmbandLinkNode, AnotherProtocolVersionIsALostArmband) {
  Line line;
  auto node = make(line);
  node.on_opened(0);
  node.on_bytes(kVersion3.data(), kVersion3.size(), 0.01);
  EXPECT_FALSE(node.connected());
  EXPECT_FALSE(node.port_open()) << "the shell closes the port";
  ASSERT_EQ(line.faults.all.size(), 1u);
  EXPECT_EQ(line.faults.all[0].fault, DeviceFault::UnsupportedVersion);
  EXPECT_NE(line.faults.all[0].text.find("protocol version 3, expected 1 or 2"), std::string::npos);
}

TEST(ArmbandLinkNode, SilenceAfterHelloIsLostOnceRetriedEverySecondAndItsReturnReported) {
  Line line;
  auto node = make(line);
  node.on_opened(0);
  node.tick(0.4);
  EXPECT_TRUE(node.port_open()) << "0.5 s for the answer";
  node.tick(0.51);
  EXPECT_FALSE(node.port_open());
  EXPECT_FALSE(node.wants_open(1.0));
  ASSERT_TRUE(node.wants_open(1.52));
  node.on_open_failed("No such file or directory", 1.52);  // unplugged
  ASSERT_TRUE(node.wants_open(2.52));
  node.on_opened(2.52);
  node.tick(3.1);  // silent again
  ASSERT_EQ(line.faults.all.size(), 1u) << "one report per loss, not per attempt";
  EXPECT_EQ(line.faults.all[0].fault, DeviceFault::NoAnswer);
  node.on_opened(4.2);
  node.on_bytes(kVersion2.data(), kVersion2.size(), 4.21);
  ASSERT_EQ(line.faults.all.size(), 2u);
  EXPECT_EQ(line.faults.count(DeviceFault::NoAnswer, /*cleared=*/true), 1u) << "back";
}

TEST(ArmbandLinkNode, CuesWaitForTheHandshakeAtMostSixteenAndAFailedWriteLosesThePort) {
  Line line;
  auto node = make(line);
  for (uint32_t k = 1; k <= 20; ++k) node.on_cue(cue(1, k));
  EXPECT_EQ(node.counters().cues_dropped, 4u);
  node.on_opened(0);
  node.tick(0.01);
  EXPECT_EQ(node.counters().cues_sent, 0u) << "not before VERSION";
  node.on_bytes(kVersion2.data(), kVersion2.size(), 0.02);
  node.tick(0.03);
  EXPECT_EQ(node.counters().cues_sent, 16u);
  line.ok = false;
  node.on_cue(cue(2, 21));
  node.tick(0.04);
  EXPECT_FALSE(node.port_open());
  EXPECT_EQ(line.faults.count(DeviceFault::NoData), 1u) << "a failed write";
}

// The firmware stops answering while the port stays open (a hung board, a USB-serial adapter
// without its Arduino): five PINGs without a reply are a loss with its reason, and the returning
// firmware clears it. Mutation checked: without the reply timeout the node stays "connected"
// forever (the previous behaviour) and no fault is reported.
TEST(ArmbandLinkNode, AnArmbandThatStopsAnsweringWithThePortOpenIsLostAndItsReturnCleared) {
  Line line;
  auto node = make(line);
  node.on_opened(0);
  node.on_bytes(kVersion2.data(), kVersion2.size(), 0.01);
  for (int k = 1; k <= 4; ++k) node.tick(0.2 * k);  // pings, no answers, 0.8 s
  EXPECT_TRUE(node.connected());
  node.tick(1.05);
  EXPECT_FALSE(node.connected());
  EXPECT_FALSE(node.port_open());
  ASSERT_EQ(line.faults.count(DeviceFault::NoData), 1u);
  EXPECT_NE(line.faults.all.back().text.find("no reply to PING"), std::string::npos) << line.faults.all.back().text;
  ASSERT_TRUE(node.wants_open(2.1));
  node.on_opened(2.1);
  node.on_bytes(kVersion2.data(), kVersion2.size(), 2.11);
  EXPECT_EQ(line.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
}

TEST(ArmbandLinkNode, AgainstTheFirmwareACueRunsTheMotorsPingsKeepItAliveAndStopQuietsIt) {
  Line line;
  auto node = make(line);
  struct Replies {
    Bytes bytes;
  } replies;
  armband band;
  armband_init(
      &band,
      [](const uint8_t* b, size_t n, void* user) {
        auto* r = static_cast<Replies*>(user);
        r->bytes.insert(r->bytes.end(), b, b + n);
      },
      &replies, 0);
  uint8_t duty[PE_MOTORS] = {};
  auto step = [&](double t) {  // one 5 ms turn of the serial line in both directions
    const uint32_t ms = static_cast<uint32_t>(t * 1000);
    for (uint8_t b : line.written) armband_rx(&band, b, ms);
    line.written.clear();
    armband_tick(&band, ms, duty);
    node.on_bytes(replies.bytes.data(), replies.bytes.size(), t);
    replies.bytes.clear();
    node.tick(t);
  };
  node.on_opened(0);
  for (int k = 1; k <= 4; ++k) step(0.005 * k);
  ASSERT_TRUE(node.connected());
  node.on_cue(cue(1));  // thesis pattern 1: all motors pulse
  bool motors_ran = false;
  for (int k = 5; k <= 200; ++k) {  // 1 s: well past the firmware's 0.5 s watchdog
    step(0.005 * k);
    for (uint8_t d : duty) motors_ran |= d > 0;
  }
  EXPECT_TRUE(motors_ran);
  EXPECT_TRUE(band.host_alive) << "PING every 200 ms keeps the firmware's watchdog fed";
  EXPECT_EQ(band.errors, 0u);
  EXPECT_GE(node.counters().acks, 5u) << "START and the PINGs acknowledged";
  EXPECT_EQ(node.counters().nacks, 0u);
  node.on_cue(cue(1, 2));
  step(1.005);
  step(1.010);
  node.stop();
  step(1.015);
  step(1.020);
  for (uint8_t d : duty) EXPECT_EQ(d, 0) << "STOP leaves the armband quiet";
}

namespace {
// The serial line between the node and the armband's firmware (armband.c), turned every 5 ms,
// with what a real USB-serial line does to it: a byte corrupted by noise in either direction,
// bytes lost, a frame arriving twice, the line silent for a while, the board resetting.
struct NoisyLine {
  Line host;  // what the node writes
  Bytes replies;
  armband band{};
  uint8_t duty[PE_MOTORS] = {};
  drv::ArmbandLinkNode node;
  double t = 0;
  bool motors_ran = false;
  // One-shot impairments: of the next START the node sends, of the next reply of the firmware.
  bool flip_to_band = false, flip_to_host = false, drop_to_band = false, duplicate_to_band = false;
  double silent_until = -1;
  int start_acks = 0;  // ACK frames of START on the line to the node

  NoisyLine() : node(make(host)) { reset_band(); }
  void reset_band() {
    armband_init(
        &band,
        [](const uint8_t* b, size_t n, void* user) {
          auto* r = static_cast<Bytes*>(user);
          r->insert(r->end(), b, b + n);
        },
        &replies, static_cast<uint32_t>(t * 1000));
  }
  // Applied to the first frame of `in` whose CMD is `cmd` (0: any); kept armed until one comes.
  static Bytes impair(const Bytes& in, uint8_t cmd, bool* flip, bool* drop, bool* duplicate) {
    if (!(*flip || *drop || *duplicate)) return in;
    for (std::size_t i = 0; i + 2 < in.size(); ++i) {
      if (in[i] != 0x7E || (cmd != 0 && in[i + 2] != cmd)) continue;
      const std::size_t end = std::min(in.size(), i + in[i + 1] + 3);  // 0x7E LEN CMD..PAYLOAD CRC
      Bytes out = in;
      if (*flip) out[i + 2] ^= 0x10;  // noise on the CMD byte
      if (*drop) out.erase(out.begin() + static_cast<long>(i + 1), out.begin() + static_cast<long>(i + 3));
      if (*duplicate)
        out.insert(out.begin() + static_cast<long>(end), in.begin() + static_cast<long>(i),
                   in.begin() + static_cast<long>(end));
      *flip = *drop = *duplicate = false;
      return out;
    }
    return in;
  }
  void step() {
    t += 0.005;
    const uint32_t ms = static_cast<uint32_t>(t * 1000);
    const bool silent = t < silent_until;
    if (node.wants_open(t)) node.on_opened(t);
    Bytes to_band = impair(host.written, PROTO_START_PATTERN, &flip_to_band, &drop_to_band, &duplicate_to_band);
    host.written.clear();
    bool no = false;
    if (!silent)
      for (uint8_t b : to_band) armband_rx(&band, b, ms);
    armband_tick(&band, ms, duty);
    for (uint8_t d : duty) motors_ran |= d > 0;
    Bytes to_host = impair(replies, 0, &flip_to_host, &no, &no);
    replies.clear();
    for (std::size_t i = 0; i + 2 < to_host.size(); ++i)  // the firmware's acknowledgements of START
      start_acks += to_host[i] == 0x7E && to_host[i + 2] == (PROTO_ACK_MASK | PROTO_START_PATTERN);
    if (!silent && node.port_open()) node.on_bytes(to_host.data(), to_host.size(), t);
    node.tick(t);
  }
  void run(double seconds) {
    for (double end = t + seconds; t < end - 1e-9;) step();
  }
  // From a quiet armband (a STOP first), a cue, then 0.3 s: did the motors run?
  bool cue_runs(uint32_t number) {
    node.on_cue(cue(0, number));
    run(0.1);
    motors_ran = false;
    node.on_cue(cue(1, number));
    run(0.3);
    return motors_ran;
  }
};
}  // namespace

// Item by item, what a real serial line does, against the firmware: each impairment is counted
// where it lands, loses at most the frame it hit, and the next cue runs the motors; a silence
// longer than the reply timeout is one reported loss that the returning line clears; a board
// reset mid-run keeps the link (the firmware needs no new HELLO). Mutations checked: a node
// that treats a garbled reply as a lost armband reports a fault here; one without the reply
// timeout never reports the 1.5 s silence.
TEST(ArmbandLinkNode, OverANoisySerialLineEveryImpairmentLosesAtMostOneFrameAndTheLinkRecovers) {
  NoisyLine line;
  const auto& faults = line.host.faults;
  line.run(0.1);
  ASSERT_TRUE(line.node.connected());
  ASSERT_TRUE(line.cue_runs(1));

  // Noise on a command (the START of cue 2): the firmware's CRC refuses it and says so (a
  // NACK), the motors stay still for that cue; the next cue runs.
  line.flip_to_band = true;
  EXPECT_FALSE(line.cue_runs(2));
  EXPECT_GE(line.node.counters().nacks, 1u) << "the firmware answered the garbled frame with a NACK";
  EXPECT_TRUE(line.cue_runs(3));

  // Noise on a reply: counted as garbled, no loss.
  line.flip_to_host = true;
  line.run(0.3);
  EXPECT_GE(line.node.counters().garbled, 1u);
  EXPECT_TRUE(line.node.connected());

  // Bytes lost from a command: that cue is lost, the firmware resynchronises on the next 0x7E.
  line.drop_to_band = true;
  EXPECT_FALSE(line.cue_runs(5));
  EXPECT_TRUE(line.cue_runs(6));

  // A command arriving twice: acknowledged twice (once without the duplicate), no harm.
  int before = line.start_acks;
  EXPECT_TRUE(line.cue_runs(7));
  EXPECT_EQ(line.start_acks - before, 1);
  before = line.start_acks;
  line.duplicate_to_band = true;
  EXPECT_TRUE(line.cue_runs(7));
  EXPECT_EQ(line.start_acks - before, 2);
  EXPECT_TRUE(line.node.connected());
  EXPECT_TRUE(faults.all.empty()) << "none of these is a lost armband";

  // The board resets (a brown-out, the reset button): the firmware needs no new HELLO, the
  // PINGs go on being answered, the next cue runs, nothing is reported.
  line.reset_band();
  line.run(0.5);
  EXPECT_TRUE(line.node.connected());
  EXPECT_TRUE(line.cue_runs(8));
  EXPECT_TRUE(faults.all.empty());

  // The line silent for 1.5 s: the firmware's watchdog stops the motors within 0.5 s; the node
  // reports one loss (NoData, no reply to PING) after its 1 s reply timeout, gives the port up,
  // reopens it a second later, and the returning armband clears the loss; cues run again.
  line.node.on_cue(cue(2, 9));  // a long pattern, still running when the line goes silent
  line.run(0.05);
  line.silent_until = line.t + 1.5;
  line.run(0.6);
  for (uint8_t d : line.duty) EXPECT_EQ(d, 0) << "the firmware's watchdog stopped the motors";
  line.run(0.6);
  ASSERT_EQ(faults.count(DeviceFault::NoData), 1u) << "one loss";
  EXPECT_NE(faults.all[0].text.find("no reply to PING"), std::string::npos) << faults.all[0].text;
  EXPECT_FALSE(line.node.connected());
  line.run(2.0);
  EXPECT_EQ(faults.count(DeviceFault::NoData), 1u) << "still one loss";
  EXPECT_EQ(faults.count(DeviceFault::NoData, /*cleared=*/true), 1u) << "the armband back";
  EXPECT_TRUE(line.node.connected());
  EXPECT_TRUE(line.cue_runs(10));
}

TEST(ArmbandLinkNode, AFleetsCueNamesItsUavAndOneUavsCueIsAVersionOneStart) {
  for (const bool old_firmware : {false, true}) {
    for (const uint8_t uav : {0, 2}) {
      Line line;
      auto node = make(line);
      node.on_opened(0);
      const Bytes& version = old_firmware ? kVersion1 : kVersion2;
      node.on_bytes(version.data(), version.size(), 0.01);
      ASSERT_TRUE(node.connected()) << "version 1 firmware is still served";
      line.written.clear();
      auto c = cue(1);
      c.uav(uav);
      node.on_cue(c);
      node.tick(0.02);
      const Bytes& expected = uav != 0 && !old_firmware ? kStartPulseUav2 : kStartPulse;
      ASSERT_GE(line.written.size(), expected.size());
      EXPECT_EQ(Bytes(line.written.begin(), line.written.begin() + static_cast<long>(expected.size())), expected)
          << "old firmware " << old_firmware << ", UAV " << int(uav);
      EXPECT_EQ(node.counters().cues_unidentified, uav != 0 && old_firmware ? 1u : 0u);
    }
  }
}
