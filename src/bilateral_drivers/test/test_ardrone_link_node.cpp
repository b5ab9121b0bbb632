// ArdroneLinkNode without sockets, DDS or a clock. The AT commands are checked against strings
// written here by hand from the AR.Drone SDK 2.0 developer guide (ch. 6: AT*REF=<seq>,290717696
// is the base with the always-set bits 18, 20, 22, 24, 28; 290718208 adds bit 9, take off;
// AT*PCMD=<seq>,<flag>,<roll>,<pitch>,<gaz>,<yaw> with floats as the int32 of their bits, so a
// pitch of -0.8 is -1085485875; AT*COMWDG=<seq>; AT*CONFIG=<seq>,"<key>","<value>"). Navdata
// comes from the device side (bilateral_device_emulation, pinned to hand-written bytes in
// test_wire_golden), never from the parser under test.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bilateral_device_emulation/ardrone_device.hpp"
#include "bilateral_drivers/ardrone_link_node.hpp"
#include "fault_recorder.hpp"
#include "lossy_link.hpp"

namespace drv = bilateral::drivers;
namespace dev = bilateral::device_side;
namespace FC = bilateral_msgs::msg::FlightCommand_Constants;
namespace WC = bilateral_msgs::msg::Warning_Constants;
using bilateral::protocols::DeviceFault;

namespace {

constexpr uint32_t kLanded = 2, kFlying = 3, kHovering = 4;  // navdata demo major control states
constexpr uint32_t kFlyingBit = 1u << 0, kEmergencyBit = 1u << 31;

struct Harness {
  std::vector<bilateral_msgs::msg::DroneStatus> statuses;
  std::string at;  // everything sent to port 5556, in order
  int triggers = 0;
  std::vector<bilateral_msgs::msg::Warning> warnings;
  drv::test::FaultRecorder faults;  // before the node, which reports to it
  drv::ArdroneLinkNode node;
  uint32_t nav_seq = 0;

  explicit Harness(bool takeoff = false)
      : node({0.3, 1.0, takeoff, "192.168.1.1"},
             {[this](const bilateral_msgs::msg::DroneStatus& s) { statuses.push_back(s); },
              [this](const std::string& a) { at += a; }, [this] { ++triggers; },
              [this](const bilateral_msgs::msg::Warning& w) { warnings.push_back(w); }, faults.outputs()},
             bilateral::nodes::stamp_from_seconds) {}

  void navdata(double t, uint32_t bits, uint32_t control_state, int32_t altitude_mm = 0) {
    dev::DroneTelemetry d;
    d.state_bits = bits;
    d.sequence = ++nav_seq;
    d.control_state = control_state;
    d.battery_percent = 87;
    d.altitude_mm = altitude_mm;
    const auto p = dev::navdata_datagram(d);
    node.on_navdata(p.data(), p.size(), t);
  }
  /// The commands sent since the last call, as the drone reads them.
  std::vector<dev::ReceivedAt> take() {
    std::size_t bad = 0;
    auto cmds = dev::read_at_commands(reinterpret_cast<const uint8_t*>(at.data()), at.size(), &bad);
    EXPECT_EQ(bad, 0u) << at;
    at.clear();
    return cmds;
  }
  static const dev::ReceivedAt* last(const std::vector<dev::ReceivedAt>& cmds, const std::string& name) {
    const dev::ReceivedAt* found = nullptr;
    for (const auto& c : cmds)
      if (c.name == name) found = &c;
    return found;
  }
  void command(uint8_t c, const std::string& who = "gui") {
    bilateral_msgs::msg::FlightCommand f;
    f.command(c);
    f.source(who);
    node.on_flight_command(f, 0);
  }
};

geometry_msgs::msg::Twist forward(double vx) {
  geometry_msgs::msg::Twist t;
  t.linear().x(vx);
  return t;
}

}  // namespace

TEST(ArdroneLinkNode, StartTriggersNavdataAsksForDemoModeAndStaysLanded) {
  Harness h;
  h.node.start(0.0);
  EXPECT_EQ(h.triggers, 1);
  EXPECT_EQ(h.at, "AT*CONFIG=1,\"general:navdata_demo\",\"TRUE\"\rAT*REF=2,290717696\r");
}

TEST(ArdroneLinkNode, CmdVelIsForwardedOnlyWhileFlyingAndFreshOtherwiseItHovers) {
  Harness h;
  h.node.start(0.0);
  h.take();
  h.navdata(0.01, 0, kLanded);
  h.node.on_cmd_vel(forward(0.8), 0.02);
  h.node.cycle(0.03);
  auto c = h.take();
  ASSERT_NE(Harness::last(c, "PCMD"), nullptr);
  EXPECT_EQ(Harness::last(c, "PCMD")->args, (std::vector<std::string>{"0", "0", "0", "0", "0"}))
      << "landed, no take-off requested: hover command";
  EXPECT_EQ(Harness::last(c, "REF")->args, std::vector<std::string>{"290717696"});

  h.command(FC::TAKEOFF);
  h.node.cycle(0.06);
  c = h.take();
  EXPECT_NE(Harness::last(c, "FTRIM"), nullptr) << "flat trim before the take-off";
  EXPECT_EQ(Harness::last(c, "REF")->args, std::vector<std::string>{"290718208"});
  h.navdata(0.07, kFlyingBit, kFlying, 800);
  h.node.on_cmd_vel(forward(0.8), 0.08);
  h.node.cycle(0.09);
  c = h.take();
  EXPECT_EQ(Harness::last(c, "PCMD")->args, (std::vector<std::string>{"1", "0", "-1085485875", "0", "0"}))
      << "vx 0.8 is pitch -0.8 (ardrone_autonomy convention)";
  h.node.cycle(0.08 + 0.31);  // cmd_vel older than 0.3 s
  c = h.take();
  EXPECT_EQ(Harness::last(c, "PCMD")->args, (std::vector<std::string>{"0", "0", "0", "0", "0"})) << "stale: hover";
}

TEST(ArdroneLinkNode, TheCommunicationWatchdogIsResetEverySecond) {
  Harness h;
  h.node.start(0.0);
  h.take();
  int comwdg = 0;
  for (int k = 1; k <= 100; ++k) {  // 3 s of 30 ms cycles
    h.node.cycle(0.03 * k);
    for (const auto& c : h.take()) comwdg += c.name == "COMWDG" ? 1 : 0;
  }
  EXPECT_EQ(comwdg, 2);  // at 1.02 s and 2.04 s; the third falls after 3.0 s
}

TEST(ArdroneLinkNode, NavdataBecomesStatusOutOfOrderAndMalformedAreDropped) {
  Harness h;
  h.node.start(0.0);
  h.navdata(0.01, kFlyingBit, kFlying, 1234);
  ASSERT_EQ(h.statuses.size(), 1u);
  EXPECT_EQ(h.statuses[0].state(), kFlying);
  EXPECT_TRUE(h.statuses[0].connected());
  EXPECT_FALSE(h.statuses[0].emergency());
  EXPECT_FLOAT_EQ(h.statuses[0].battery_percent(), 87.0f);
  EXPECT_FLOAT_EQ(h.statuses[0].altitude_m(), 1.234f);
  EXPECT_EQ(h.statuses[0].header().frame_id(), "base_link");
  h.nav_seq = 0;  // an older sequence number: dropped
  h.navdata(0.02, kFlyingBit, kFlying);
  EXPECT_EQ(h.statuses.size(), 1u);
  EXPECT_EQ(h.node.out_of_order(), 1u);
  std::vector<uint8_t> junk(40, 0x55);
  h.node.on_navdata(junk.data(), junk.size(), 0.03);
  EXPECT_EQ(h.node.malformed(), 1u);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 1u);
  EXPECT_EQ(h.node.stats_json(), "{\"malformed\":1,\"out_of_order\":1,\"refused_commands\":0}");
}

TEST(ArdroneLinkNode, SilentNavdataIsLostTheTriggerRepeatedAndNoTakeOffAfterItReturns) {
  Harness h(/*takeoff=*/true);
  h.node.start(0.0);
  h.navdata(0.01, kFlyingBit, kFlying);
  h.node.cycle(0.02);
  EXPECT_EQ(Harness::last(h.take(), "REF")->args, std::vector<std::string>{"290718208"});
  for (int k = 1; k <= 30; ++k) h.node.check(0.01 + 0.1 * k);  // 3 s of silence
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  EXPECT_GE(h.triggers, 3) << "the trigger is re-sent every second";
  h.take();
  h.navdata(3.2, 0, kLanded);  // back, e.g. after a battery swap, on the ground
  EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
  h.node.cycle(3.21);
  EXPECT_EQ(Harness::last(h.take(), "REF")->args, std::vector<std::string>{"290717696"})
      << "no take-off without a new request";
}

TEST(ArdroneLinkNode, RefusedFlightCommandsAreWarningsNamingTheRequester) {
  Harness h;
  h.node.start(0.0);
  h.navdata(0.01, kFlyingBit, kFlying);
  h.command(FC::RESET_EMERGENCY, "ros2 cli");  // on a drone flying normally it would cut the motors
  h.command(9);
  EXPECT_EQ(h.node.refused(), 2u);
  ASSERT_EQ(h.warnings.size(), 2u);
  EXPECT_EQ(h.warnings[0].code(), WC::UNSAFE_VALUE_REFUSED);
  EXPECT_NE(h.warnings[0].text().find("ros2 cli"), std::string::npos);
  EXPECT_NE(h.warnings[1].text().find("unknown flight command 9"), std::string::npos);
}

TEST(ArdroneLinkNode, TheDronesOwnEmergencyIsReportedAndItsEndCleared) {
  Harness h;
  h.node.start(0.0);
  h.navdata(0.01, 0, kLanded);
  h.navdata(0.02, kEmergencyBit, kLanded);
  EXPECT_EQ(h.faults.count(DeviceFault::DeviceEmergency), 1u);
  EXPECT_TRUE(h.statuses.back().emergency());
  h.navdata(0.03, kEmergencyBit, kLanded);
  EXPECT_EQ(h.faults.count(DeviceFault::DeviceEmergency), 1u) << "once per emergency";
  h.navdata(0.04, 0, kLanded);
  EXPECT_EQ(h.faults.count(DeviceFault::DeviceEmergency, /*cleared=*/true), 1u);
}

TEST(ArdroneLinkNode, ShutdownLandsWithRepeatedBaseReferences) {
  Harness h(/*takeoff=*/true);
  h.node.start(0.0);
  h.take();
  h.node.land_on_exit();
  const auto c = h.take();
  ASSERT_EQ(c.size(), 10u);
  for (const auto& r : c) {
    EXPECT_EQ(r.name, "REF");
    EXPECT_EQ(r.args, std::vector<std::string>{"290717696"});
  }
}

TEST(ArdroneLinkNode, BadTimeoutsAreRefused) {
  const drv::ArdroneLinkNode::Outputs none{};
  EXPECT_THROW(drv::ArdroneLinkNode({0, 1, false, "x"}, none, bilateral::nodes::stamp_from_seconds),
               std::invalid_argument);
  EXPECT_THROW(drv::ArdroneLinkNode({0.3, 0, false, "x"}, none, bilateral::nodes::stamp_from_seconds),
               std::invalid_argument);
}

// The navdata link of a flying drone, impaired one way at a time (lossy_link.hpp): 3.5 s of
// navdata at 15 Hz, the driver cycling every 30 ms. What each impairment must do; the silence
// (1.5 s, under the 2 s blind hover) is flown through without a landing.
TEST(ArdroneLinkNode, OverALossyNavdataLinkEachImpairmentHasItsDocumentedEffect) {
  using namespace drv::test;
  constexpr int kNav = 53;
  for (Impairment imp : every_impairment()) {
    SCOPED_TRACE(name(imp));
    Harness h(/*takeoff=*/true);
    h.node.start(0.0);
    std::vector<Datagram> sent;
    for (int k = 0; k < kNav; ++k) {
      dev::DroneTelemetry d;
      d.state_bits = kFlyingBit;
      d.sequence = static_cast<uint32_t>(k + 1);
      d.control_state = kFlying;
      sent.push_back({k / 15.0, dev::navdata_datagram(d)});
    }
    const auto got = through_link(sent, imp);
    std::size_t next = 0;
    int landing_refs = 0;
    for (double t = 0.03; t < 3.6; t += 0.03) {
      for (; next < got.size() && got[next].t <= t; ++next)
        h.node.on_navdata(got[next].bytes.data(), got[next].bytes.size(), t);
      h.node.check(t);
      h.at.clear();
      h.node.cycle(t);
      if (t > 0.2 && h.at.find("290717696") != std::string::npos) ++landing_refs;  // REF base: land
    }
    EXPECT_EQ(landing_refs, 0) << "the drone is never told to land";
    EXPECT_TRUE(h.node.flight().want_flying());
    switch (imp) {
      case Impairment::DropOne:
        EXPECT_EQ(h.statuses.size(), static_cast<std::size_t>(kNav - 1));
        break;
      case Impairment::DropEvery:
        EXPECT_EQ(h.statuses.size(), static_cast<std::size_t>(kNav - kNav / 10));
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
        break;
      case Impairment::Delay:
        EXPECT_EQ(h.statuses.size(), static_cast<std::size_t>(kNav));
        break;
      case Impairment::Duplicate:
        EXPECT_EQ(h.statuses.size(), static_cast<std::size_t>(kNav)) << "each navdata once";
        EXPECT_EQ(h.node.out_of_order(), static_cast<uint64_t>(kNav / 10));
        break;
      case Impairment::Reorder:
        EXPECT_EQ(h.statuses.size(), static_cast<std::size_t>(kNav - kNav / 10)) << "the overtaken one is stale";
        break;
      case Impairment::Silence:
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
        EXPECT_EQ(h.faults.count(DeviceFault::FailsafeAction), 0u) << "1.5 s is hovered through";
        break;
    }
  }
}

// A longer outage ends in the failsafe landing, announced; and the emergency over a link that
// loses its first datagram is held until navdata shows it, its confirmation clearing nothing
// unreported. Mutation checked: the one-cycle emergency edge (the previous driver) leaves the
// second cycle without the bit.
TEST(ArdroneLinkNode, ALongOutageLandsAnnouncedAndAnEmergencyIsHeldUntilNavdataShowsIt) {
  Harness h(/*takeoff=*/true);
  h.node.start(0.0);
  h.navdata(0.01, kFlyingBit, kFlying);
  for (double t = 0.03; t < 4.0; t += 0.03) {
    h.node.check(t);
    h.node.cycle(t);
  }
  EXPECT_EQ(h.faults.count(DeviceFault::FailsafeAction), 1u);
  EXPECT_FALSE(h.node.flight().want_flying());
  h.take();

  Harness e(/*takeoff=*/true);
  e.node.start(0.0);
  e.navdata(0.01, kFlyingBit, kFlying);
  e.command(FC::EMERGENCY);
  e.node.cycle(0.03);  // this datagram is lost on the link
  e.take();
  e.node.cycle(0.06);
  ASSERT_NE(Harness::last(e.take(), "REF"), nullptr);
  e.node.cycle(0.09);
  const auto c = e.take();
  EXPECT_EQ(Harness::last(c, "REF")->args, std::vector<std::string>{"290717952"}) << "still held 60 ms later";
  e.navdata(0.10, kEmergencyBit, kLanded);
  e.node.cycle(0.12);
  EXPECT_EQ(Harness::last(e.take(), "REF")->args, std::vector<std::string>{"290717696"}) << "dropped once confirmed";
  EXPECT_EQ(e.faults.count(DeviceFault::CommandUnconfirmed), 0u);
}

// What the node publishes when a command is never confirmed: an EMERGENCY navdata never shows
// within 1 s is one COMMAND_UNCONFIRMED fault naming it (the REF bit no longer held after it);
// a take-off navdata never shows within 5 s another, cleared when a later take-off works.
// Mutation checked: a node ignoring the cycle's `unconfirmed` reports nothing here.
TEST(ArdroneLinkNode, CommandsTheDroneNeverConfirmsAreReportedAsUnconfirmed) {
  Harness e(/*takeoff=*/true);
  e.node.start(0.0);
  e.navdata(0.01, kFlyingBit, kFlying);
  e.command(FC::EMERGENCY);
  double t = 0.03;
  for (; t < 1.5; t += 0.03) {
    e.navdata(t, kFlyingBit, kFlying);  // the drone flies on: it never saw the bit
    e.node.cycle(t);
  }
  ASSERT_EQ(e.faults.count(DeviceFault::CommandUnconfirmed), 1u);
  EXPECT_NE(e.faults.all.back().text.find("EMERGENCY"), std::string::npos) << e.faults.all.back().text;
  e.take();
  e.node.cycle(t);
  EXPECT_EQ(Harness::last(e.take(), "REF")->args, std::vector<std::string>{"290717696"}) << "given up: not held";

  Harness g(/*takeoff=*/true);
  g.node.start(0.0);
  for (t = 0.01; t < 6.0; t += 0.03) {
    g.navdata(t, 0, kLanded);  // stays on the ground
    g.node.cycle(t);
  }
  ASSERT_EQ(g.faults.count(DeviceFault::CommandUnconfirmed), 1u);
  EXPECT_NE(g.faults.all.back().text.find("TAKE-OFF"), std::string::npos) << g.faults.all.back().text;
  EXPECT_FALSE(g.node.flight().want_flying());
  g.command(FC::TAKEOFF);
  for (double end = t + 1.0; t < end; t += 0.03) {
    g.navdata(t, kFlyingBit, kHovering);
    g.node.cycle(t);
  }
  EXPECT_EQ(g.faults.count(DeviceFault::CommandUnconfirmed, /*cleared=*/true), 1u) << "the second take-off worked";

  // A take-off given up, then within 5 s an EMERGENCY the drone never shows: two episodes, the
  // second announced too (one fault kind for three commands: the first is closed first).
  // Mutation checked: without closing the take-off's episode the EMERGENCY is the same episode,
  // which a rate-limited fault log (DeviceWarnings) would not announce.
  Harness k(/*takeoff=*/true);
  k.node.start(0.0);
  for (t = 0.01; t < 5.5; t += 0.03) {
    k.navdata(t, 0, kLanded);
    k.node.cycle(t);
  }
  ASSERT_EQ(k.faults.count(DeviceFault::CommandUnconfirmed), 1u);
  k.command(FC::EMERGENCY);
  for (double end = t + 1.5; t < end; t += 0.03) {
    k.navdata(t, 0, kLanded);
    k.node.cycle(t);
  }
  ASSERT_EQ(k.faults.count(DeviceFault::CommandUnconfirmed), 2u);
  EXPECT_EQ(k.faults.count(DeviceFault::CommandUnconfirmed, /*cleared=*/true), 1u) << "the take-off's episode closed";
  EXPECT_NE(k.faults.all.back().text.find("EMERGENCY"), std::string::npos) << k.faults.all.back().text;
}

// A drone that rebooted during a navdata outage counts its navdata sequence from 1 again: the
// new stream is read (not dropped as out of order: the order is forgotten on the loss, and the
// sequence filter takes a restart), the reboot is recognised, and the drone, back on the ground
// within the blind hover, is told to land: no take-off unasked. Mutation checked: without the
// flight's rule for navdata returning within the blind hover, the take-off level and its trim
// are sent again here.
TEST(ArdroneLinkNode, ADroneThatRebootedDuringAnOutageIsReadAgainAndNotTakenOffUnasked) {
  Harness h(/*takeoff=*/true);
  h.node.start(0.0);
  double t = 0.01;
  for (; t < 1.0; t += 0.03) {
    h.navdata(t, kFlyingBit, kHovering);
    h.node.check(t);
    h.node.cycle(t);
  }
  const std::size_t before = h.statuses.size();
  for (double end = t + 1.5; t < end; t += 0.03) {  // silent: rebooting
    h.node.check(t);
    h.node.cycle(t);
  }
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  h.nav_seq = 0;  // the rebooted drone counts from 1
  for (double end = t + 0.5; t < end; t += 0.03) {
    h.navdata(t, 0, kLanded);
    h.node.check(t);
    h.node.cycle(t);
  }
  EXPECT_GE(h.statuses.size(), before + 10) << "the rebooted drone's navdata is read";
  EXPECT_EQ(h.statuses.back().navdata_sequence(), h.nav_seq);
  EXPECT_FALSE(h.node.flight().want_flying()) << "back on the ground after the outage: no take-off unasked";
  h.take();
  h.node.cycle(t);
  const auto c = h.take();
  EXPECT_EQ(Harness::last(c, "REF")->args, std::vector<std::string>{"290717696"});
  EXPECT_EQ(Harness::last(c, "FTRIM"), nullptr);
}
