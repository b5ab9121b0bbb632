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
const Bytes kHello = {0x7E, 0x02, 0x01, 0x01, 0xC4};                 // HELLO, host version 1
const Bytes kVersion1 = {0x7E, 0x04, 0x81, 0x01, 0x01, 0x00, 0xD6};  // VERSION 1, firmware 1.0
const Bytes kVersion2 = {0x7E, 0x04, 0x81, 0x02, 0x01, 0x00, 0x6B};  // VERSION 2 (not ours)
const Bytes kAckStart5 = {0x7E, 0x02, 0x82, 0x05, 0x51};             // ACK of START seq 5
const Bytes kNackUnknown9 = {0x7E, 0x03, 0xE0, 0x02, 0x09, 0xE1};    // NACK: unknown command 0x09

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
  node.on_bytes(kVersion1.data(), kVersion1.size(), 0.01);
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
  node.on_bytes(kVersion2.data(), kVersion2.size(), 0.01);
  EXPECT_FALSE(node.connected());
  EXPECT_FALSE(node.port_open()) << "the shell closes the port";
  ASSERT_EQ(line.faults.all.size(), 1u);
  EXPECT_EQ(line.faults.all[0].fault, DeviceFault::UnsupportedVersion);
  EXPECT_NE(line.faults.all[0].text.find("protocol version 2, expected 1"), std::string::npos);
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
  node.on_bytes(kVersion1.data(), kVersion1.size(), 4.21);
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
  node.on_bytes(kVersion1.data(), kVersion1.size(), 0.02);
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
  node.on_bytes(kVersion1.data(), kVersion1.size(), 0.01);
  for (int k = 1; k <= 4; ++k) node.tick(0.2 * k);  // pings, no answers, 0.8 s
  EXPECT_TRUE(node.connected());
  node.tick(1.05);
  EXPECT_FALSE(node.connected());
  EXPECT_FALSE(node.port_open());
  ASSERT_EQ(line.faults.count(DeviceFault::NoData), 1u);
  EXPECT_NE(line.faults.all.back().text.find("no reply to PING"), std::string::npos) << line.faults.all.back().text;
  ASSERT_TRUE(node.wants_open(2.1));
  node.on_opened(2.1);
  node.on_bytes(kVersion1.data(), kVersion1.size(), 2.11);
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
