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
  EXPECT_EQ(f.cycle(seq).commands, "AT*FTRIM=4,\rAT*REF=5,290718208\r")
      << "every take-off REF sent while on the ground carries its trim (one datagram: lost together)";
  f.on_navdata(1, kHovering);
  const auto c = f.cycle(seq);
  EXPECT_EQ(c.commands, "AT*REF=6,290718208\r") << "airborne: no more trim, the level is held";
  EXPECT_TRUE(c.pcmd_allowed);
  EXPECT_EQ(f.request(Req::Land), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=7,290717696\r");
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

// The emergency bit is held until navdata shows the emergency (node-ar-drone's Client.js holds it
// the same way for disableEmergency), so losing the first datagram loses nothing: the drone
// takes the first REF that arrives as the rising edge. Mutation checked: setting the bit for one
// cycle only (the previous behaviour) fails the second cycle's expectation.
TEST(ArdroneFlight, TheEmergencyBitIsHeldUntilNavdataShowsItThenAGroundEmergencyCanBeCleared) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.on_navdata(0, kLanded);
  EXPECT_EQ(f.request(Req::Emergency), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=1,290717952\r");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=2,290717952\r") << "held: the first datagram may be lost";
  EXPECT_TRUE(f.edge_held());
  f.on_navdata(kEmergencyBit, kLanded);
  EXPECT_FALSE(f.edge_held()) << "confirmed by navdata";
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=3,290717696\r") << "bit 8 clear again: the next edge is possible";
  EXPECT_TRUE(f.in_emergency());
  EXPECT_NE(f.request(Req::Takeoff), "") << "take-off in emergency is refused";
  EXPECT_NE(f.request(Req::Emergency), "") << "already in emergency: no second edge (it would clear it)";
  EXPECT_EQ(f.request(Req::ResetEmergency), "");
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=4,290717952\r") << "the reset edge";
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=5,290717952\r") << "held until navdata clears the flag";
  f.on_navdata(0, kLanded);
  EXPECT_FALSE(f.in_emergency());
  EXPECT_EQ(f.cycle(seq).commands, "AT*REF=6,290717696\r");
  EXPECT_EQ(f.request(Req::Takeoff), "") << "the next take-off works";
  EXPECT_EQ(f.cycle(seq).commands, "AT*FTRIM=7,\rAT*REF=8,290718208\r");
}

// A change the drone never shows is given up after kConfirmCycles and reported once.
TEST(ArdroneFlight, AnEmergencyNavdataNeverConfirmsIsGivenUpAfterItsDeadlineAndReported) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.on_navdata(1, kFlying);
  f.request(Req::Emergency);
  int held = 0, reported = 0;
  for (int k = 0; k < 2 * pr::ArdroneFlight::kConfirmCycles; ++k) {
    const auto c = f.cycle(seq);
    held += c.commands.find("290717952") != std::string::npos ? 1 : 0;
    reported += c.unconfirmed == "emergency" ? 1 : 0;
  }
  EXPECT_EQ(held, pr::ArdroneFlight::kConfirmCycles);
  EXPECT_EQ(reported, 1);
  EXPECT_FALSE(f.want_flying()) << "and the drone is told to land";
}

// Navdata lost in flight: hover blind (take-off level held, no cmd_vel) for kBlindHoverCycles,
// then land, announced; navdata back in time and still airborne resumes the flight. Mutation
// checked: landing at once on the loss (the previous policy) fails the first expectation.
TEST(ArdroneFlight, NavdataLostInFlightHoversThenLandsUnlessItReturns) {
  for (bool returns : {false, true}) {
    pr::ArdroneFlight f;
    uint32_t seq = 0;
    f.request(Req::Takeoff);
    f.on_navdata(1, kFlying);
    f.on_connection_lost();
    EXPECT_TRUE(f.blind_hover());
    int takeoff_level = 0, landings = 0, pcmd = 0;
    for (int k = 0; k < pr::ArdroneFlight::kBlindHoverCycles + 10; ++k) {
      if (returns && k == 30) f.on_navdata(1, kHovering);
      const auto c = f.cycle(seq);
      takeoff_level += c.commands.find("290718208") != std::string::npos ? 1 : 0;
      landings += c.failsafe_landing ? 1 : 0;
      pcmd += c.pcmd_allowed ? 1 : 0;
    }
    if (returns) {
      EXPECT_EQ(landings, 0);
      EXPECT_TRUE(f.want_flying());
      EXPECT_EQ(pcmd, pr::ArdroneFlight::kBlindHoverCycles + 10 - 30) << "cmd_vel again once navdata is back";
    } else {
      EXPECT_EQ(landings, 1);
      EXPECT_EQ(takeoff_level, pr::ArdroneFlight::kBlindHoverCycles - 1) << "held while hovering blind";
      EXPECT_FALSE(f.want_flying());
      EXPECT_EQ(pcmd, 0) << "no cmd_vel without navdata";
    }
  }
}

// Navdata back within the blind hover from a drone that is taking off or counts its navdata
// from below (it rebooted and took the held take-off level for a request): it is told to land.
TEST(ArdroneFlight, ADroneThatComesBackTakingOffOrRebootedAfterALossIsToldToLand) {
  for (int variant = 0; variant < 2; ++variant) {
    pr::ArdroneFlight f;
    uint32_t seq = 0;
    f.request(Req::Takeoff);
    f.on_navdata(1, kFlying);
    f.on_connection_lost();
    f.cycle(seq);
    if (variant == 0)
      f.on_navdata(1, 6);  // taking off
    else
      f.on_navdata(1, kHovering, /*restarted=*/true);
    EXPECT_FALSE(f.want_flying()) << variant;
    EXPECT_EQ(f.cycle(seq).commands.find("290718208"), std::string::npos) << variant;
  }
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

// A take-off the drone never performs (navdata shows it on the ground 5 s on: a low battery, a
// drone that refuses) is given up and reported once, and the level dropped: the same drone put
// down later never takes off unasked. Mutation checked: without the deadline the take-off level
// and its trims go on forever and nothing is reported.
TEST(ArdroneFlight, ATakeOffTheDroneNeverPerformsIsGivenUpAfterFiveSecondsAndReported) {
  pr::ArdroneFlight f;
  uint32_t seq = 0;
  f.request(Req::Takeoff);
  int unconfirmed = 0, cycles_with_level = 0;
  for (int k = 0; k < 400; ++k) {  // 12 s of 30 ms cycles, navdata on the ground throughout
    f.on_navdata(0, kLanded);
    const auto c = f.cycle(seq);
    unconfirmed += c.unconfirmed == "takeoff";
    cycles_with_level += c.commands.find("290718208") != std::string::npos;
  }
  EXPECT_EQ(unconfirmed, 1);
  EXPECT_EQ(cycles_with_level, pr::ArdroneFlight::kTakeoffCycles) << "about 5 s of take-off level, then none";
  EXPECT_FALSE(f.want_flying());
  // A take-off that works (airborne within the deadline) is never given up.
  pr::ArdroneFlight g;
  g.request(Req::Takeoff);
  for (int k = 0; k < 400; ++k) {
    g.on_navdata(k < 60 ? 0 : 1, k < 60 ? kLanded : kHovering);
    EXPECT_TRUE(g.cycle(seq).unconfirmed.empty());
  }
  EXPECT_TRUE(g.want_flying());
}
