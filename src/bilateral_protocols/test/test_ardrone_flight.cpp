// The AR.Drone flight state machine against the byte strings of the AR.Drone SDK 2.0 developer
// guide, written here by hand: AT*REF=<seq>,290717696 (0x11540000, the always-set bits 18, 20,
// 22, 24, 28), 290718208 (+ bit 9, take off), 290717952 (+ bit 8, emergency edge);
// AT*FTRIM=<seq>, (flat trim); AT*CTRL=<seq>,5,0 (ACK_CONTROL_MODE, the answer to navdata's
// command-ACK bit 6). Navdata state bit 31 is the emergency flag (ardrone_api.h).
#include <gtest/gtest.h>

#include "bilateral_protocols/ardrone_flight.hpp"

namespace pr = bilateral::protocols;
using Req = pr::ArdroneFlight::Request;

namespace {
constexpr uint32_t kLanded = 2, kFlying = 3, kHovering = 4;  // demo ctrl_state >> 16
constexpr uint32_t kEmergencyBit = 1u << 31, kCommandAckBit = 1u << 6;
}  // namespace

TEST(ArdroneFlight, TakeOffFromTheGroundIsTrimmedThenRepeatedUntilAirborne) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  EXPECT_EQ(f.request(Req::Takeoff), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=1,290717696\r") << "no navdata yet: nothing is known, stay down";
  f.on_navdata(0, kLanded);
  EXPECT_EQ(f.cycle(seq).commands, "AT*FTRIM=2,\rAT*REF=3,290718208\r");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=4,290718208\r") << "trim once per take-off";
  f.on_navdata(1, kHovering);
  const auto c = f.cycle(seq);
  EXPECT_EQ(c.commands, "AT*REF=5,290718208\r") << "the level is held while flying";
  EXPECT_TRUE(c.pcmd_allowed);
  EXPECT_EQ(f.request(Req::Land), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=6,290717696\r");
  EXPECT_FALSE(f.cycle(seq).pcmd_allowed);
}

TEST(ArdroneFlight, ResetEmergencyOnADroneFlyingNormallyIsRefusedItWouldCutTheMotors) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.request(Req::Takeoff);
  f.on_navdata(1, kFlying);
  EXPECT_NE(f.request(Req::ResetEmergency), "");
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(f.cycle(seq).commands.find("290717952"), std::string::npos) << "no emergency edge";
  }
  EXPECT_TRUE(f.want_flying()) << "and it keeps flying";
}

TEST(ArdroneFlight, AnEmergencyIsOneEdgeAndAGroundEmergencyCanBeCleared) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.on_navdata(0, kLanded);
  EXPECT_EQ(f.request(Req::Emergency), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=1,290717952\r");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=2,290717696\r") << "bit 8 clear again: the next edge is possible";
  f.on_navdata(kEmergencyBit, kLanded);
  EXPECT_TRUE(f.in_emergency());
  EXPECT_NE(f.request(Req::Takeoff), "") << "take-off in emergency is refused";
  EXPECT_NE(f.request(Req::Emergency), "") << "already in emergency: no second edge (it would clear it)";
  EXPECT_EQ(f.request(Req::ResetEmergency), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=3,290717952\r") << "the reset edge";
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=4,290717696\r");
  f.on_navdata(0, kLanded);
  EXPECT_FALSE(f.in_emergency());
  EXPECT_EQ(f.request(Req::Takeoff), "") << "the next take-off works";
  EXPECT_EQ(f.cycle(seq).commands, "AT*FTRIM=5,\rAT*REF=6,290718208\r");
}

TEST(ArdroneFlight, AfterAReconnectionThereIsNoTakeOffWithoutANewRequest) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.request(Req::Takeoff);
  f.on_navdata(1, kHovering);
  f.on_connection_lost();  // battery swap
  f.on_navdata(0, kLanded);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(f.cycle(seq).commands.find("290718208"), std::string::npos);
  EXPECT_FALSE(f.want_flying());
  EXPECT_NE(f.request(Req::ResetEmergency), "") << "not in emergency";
}

// A take-off asked for before the drone ever answered (--takeoff on start, the drone still
// booting or its navdata trigger lost) is not a reconnection: it waits for the first navdata.
TEST(ArdroneFlight, ATakeOffRequestedBeforeTheFirstNavdataSurvivesTheTimeoutsUntilTheDroneAnswers) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  EXPECT_EQ(f.request(Req::Takeoff), "");
  f.on_connection_lost();  // the navdata timeout ran out: nothing was ever received
  f.on_connection_lost();
  EXPECT_TRUE(f.want_flying());
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=1,290717696\r") << "still nothing known: stay down";
  f.on_navdata(0, kLanded);
  EXPECT_EQ(f.cycle(seq).commands, "AT*FTRIM=2,\rAT*REF=3,290718208\r") << "trimmed, then the take-off";
}

TEST(ArdroneFlight, TheCommandAckBitIsAnsweredWithCtrlFive) {
  pr::ArdroneFlight f;
  uint32_t seq = 10;
  f.on_navdata(kCommandAckBit, kLanded);
  EXPECT_EQ(f.cycle(seq).commands, "AT*CTRL=11,5,0\rAT*REF=12,290717696\r");
  f.on_navdata(0, kLanded);
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=13,290717696\r") << "acknowledged: the bit cleared";
}
