// NatNetClientNode without sockets, DDS or a clock. The server's packets come from the device side
// (bilateral_device_emulation, written from the NatNet SDK's packet description and pinned to
// hand-written bytes in test_wire_golden), never from the parser under test; expected positions,
// velocities and verdicts are worked out here by hand.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "bilateral_device_emulation/natnet_server.hpp"
#include "bilateral_drivers/natnet_client_node.hpp"
#include "bilateral_drivers/natnet_receive.hpp"
#include "fault_recorder.hpp"
#include "lossy_link.hpp"

namespace drv = bilateral::drivers;
namespace dev = bilateral::device_side;
using bilateral::protocols::DeviceFault;

namespace {

struct Harness {
  std::vector<nav_msgs::msg::Odometry> states;
  std::vector<std::vector<uint8_t>> commands;
  drv::test::FaultRecorder faults;  // before the node, which reports to it
  drv::NatNetClientNode node;
  uint8_t major = 3, minor = 0;

  explicit Harness(drv::NatNetClientNode::Config cfg = {})
      : node(with_where(cfg),
             {[this](const nav_msgs::msg::Odometry& o) { states.push_back(o); },
              [this](const std::vector<uint8_t>& c) { commands.push_back(c); }, faults.outputs()},
             bilateral::nodes::stamp_from_seconds, 0.0) {}
  static drv::NatNetClientNode::Config with_where(drv::NatNetClientNode::Config c) {
    c.where = "10.0.0.2:1510";
    return c;
  }

  void server_info(double t, uint8_t maj = 3, uint8_t min = 0) {
    major = maj;
    minor = min;
    const auto p = dev::natnet_server_info("Motive", maj, min);
    node.on_packet(p.data(), p.size(), t, true);
  }
  void frame(double t, int32_t number, double timestamp_s, const std::vector<dev::MocapRigidBody>& bodies,
             bool command_socket = false) {
    dev::MocapFrame f;
    f.number = number;
    f.timestamp_s = timestamp_s;
    f.bodies = bodies;
    const auto p = dev::natnet_frame(f, major, minor);
    node.on_packet(p.data(), p.size(), t, command_socket);
  }
  std::size_t sent(uint16_t id) const {
    std::size_t k = 0;
    for (const auto& c : commands) k += dev::natnet_is_message(c.data(), c.size(), id) ? 1 : 0;
    return k;
  }
};

dev::MocapRigidBody body_at(float x, float y, float z, int32_t id = 1) {
  dev::MocapRigidBody b;
  b.id = id;
  b.x = x;
  b.y = y;
  b.z = z;
  return b;
}

}  // namespace

TEST(NatNetClientNode, ConnectsLearnsTheVersionThenPublishesTheBodyAndKeepsTheSubscriptionAlive) {
  Harness h;
  h.node.tick(0.0);
  EXPECT_EQ(h.sent(0), 1u) << "NAT_CONNECT at once";
  h.frame(0.01, 1, 0.01, {body_at(1, 2, 1)});
  EXPECT_TRUE(h.states.empty()) << "no layout before the server info";
  EXPECT_EQ(h.node.counters().before_version, 1u);
  h.server_info(0.02);
  EXPECT_EQ(h.node.version(), "3.0");
  h.frame(0.03, 2, 0.02, {body_at(1, 2, 1)});
  ASSERT_EQ(h.states.size(), 1u);
  EXPECT_NEAR(h.states[0].pose().pose().position().x(), 1.0, 1e-6);
  EXPECT_NEAR(h.states[0].pose().pose().position().y(), 2.0, 1e-6);
  EXPECT_NEAR(h.states[0].pose().pose().position().z(), 1.0, 1e-6);
  EXPECT_EQ(h.sent(10), 0u);
  for (int k = 1; k <= 110; ++k) {
    h.node.tick(0.03 + 0.01 * k);
    h.frame(0.03 + 0.01 * k, 2 + k, 0.02 + 0.01 * k, {body_at(1, 2, 1)});
  }
  EXPECT_EQ(h.sent(10), 1u) << "NAT_KEEPALIVE once a second";
  EXPECT_EQ(h.sent(0), 1u) << "no reconnect while frames arrive";
  EXPECT_EQ(h.node.counters().gaps, 0u);
}

TEST(NatNetClientNode, VelocityComesFromTheFramesTimestampsNotFromArrival) {
  drv::NatNetClientNode::Config cfg;
  cfg.velocity_alpha = 1.0;  // no filtering: the estimate is the last difference quotient
  Harness h(cfg);
  h.server_info(0.0);
  // Two frames 10 ms apart on Motive's clock that arrive 0.1 ms apart; 15.7 mm moved.
  h.frame(1.0000, 1, 5.000, {body_at(0.0f, 0, 1)});
  h.frame(1.0001, 2, 5.010, {body_at(0.0157f, 0, 1)});
  ASSERT_EQ(h.states.size(), 2u);
  EXPECT_NEAR(h.states[1].twist().twist().linear().x(), 1.57, 1e-3);
}

TEST(NatNetClientNode, NoVelocityAcrossATrackingLossAndUntrackedFramesPublishNothing) {
  drv::NatNetClientNode::Config cfg;
  cfg.velocity_alpha = 1.0;
  Harness h(cfg);
  h.server_info(0.0);
  h.frame(0.01, 1, 0.01, {body_at(0, 0, 1)});
  auto lost = body_at(5, 5, 1);
  lost.tracked = false;
  h.frame(0.02, 2, 0.02, {lost});
  EXPECT_EQ(h.states.size(), 1u);
  EXPECT_EQ(h.node.counters().untracked, 1u);
  h.frame(0.03, 3, 0.03, {body_at(1, 0, 1)});  // 1 m in 20 ms would be 50 m/s
  ASSERT_EQ(h.states.size(), 2u);
  EXPECT_NEAR(h.states[1].twist().twist().linear().x(), 0.0, 1e-9);
}

TEST(NatNetClientNode, AYUpStreamIsTurnedZUpAndAYUpStreamReadAsZUpIsReported) {
  drv::NatNetClientNode::Config cfg;
  cfg.y_up = true;
  Harness h(cfg);
  h.server_info(0.0);
  h.frame(0.01, 1, 0.01, {body_at(1.0f, 1.5f, -2.0f)});  // Y-up: 1.5 m high, 2 m along +y of the map
  ASSERT_EQ(h.states.size(), 1u);
  EXPECT_NEAR(h.states[0].pose().pose().position().x(), 1.0, 1e-6);
  EXPECT_NEAR(h.states[0].pose().pose().position().y(), 2.0, 1e-6);
  EXPECT_NEAR(h.states[0].pose().pose().position().z(), 1.5, 1e-6);

  Harness z;  // configured Z-up, but the stream is Y-up: the body sits 2 m under the floor
  z.server_info(0.0);
  for (int k = 1; k <= 60; ++k) z.frame(0.015 * k, k, 0.015 * k, {body_at(1.0f, 1.5f, -2.0f)});
  EXPECT_EQ(z.faults.count(DeviceFault::WrongUpAxis), 0u) << "not within the first second";
  z.frame(1.5, 61, 1.5, {body_at(1.0f, 1.5f, -2.0f)});
  ASSERT_EQ(z.faults.count(DeviceFault::WrongUpAxis), 1u);
  bool names_fix = false;
  for (const auto& f : z.faults.all) names_fix |= f.text.find("--up-axis y") != std::string::npos;
  EXPECT_TRUE(names_fix);
}

// The first states after a tracking loss (or a restart) carry no old velocity: the filter starts
// again from the first difference. Mutation checked: keeping the old estimate (the previous
// behaviour) gives 0.35 m/s on the first state after the loss and a blend after it.
TEST(NatNetClientNode, AfterATrackingLossTheVelocityStartsAfreshWithoutTheOldEstimate) {
  Harness h;  // the default filter, alpha 0.3
  h.server_info(0.0);
  for (int k = 0; k <= 50; ++k) h.frame(0.01 * k, k + 1, 0.01 * k, {body_at(0.005f * k, 0, 1)});  // 0.5 m/s
  EXPECT_NEAR(h.states.back().twist().twist().linear().x(), 0.5, 0.01);
  auto lost = body_at(0.3f, 0, 1);
  lost.tracked = false;
  h.frame(0.52, 53, 0.52, {lost});
  h.frame(0.53, 54, 0.53, {body_at(0.30f, 0, 1)});  // tracked again, hovering
  EXPECT_NEAR(h.states.back().twist().twist().linear().x(), 0.0, 1e-9) << "no old velocity on the first state";
  h.frame(0.54, 55, 0.54, {body_at(0.30f, 0, 1)});
  EXPECT_NEAR(h.states.back().twist().twist().linear().x(), 0.0, 1e-6) << "nor blended into the next";
}

// The yaw rate comes from Motive's orientation and clock, unwrapped across +-180 deg.
TEST(NatNetClientNode, TheYawRateIsMeasuredAcrossTheWrap) {
  drv::NatNetClientNode::Config cfg;
  cfg.velocity_alpha = 1.0;
  Harness h(cfg);
  h.server_info(0.0);
  auto yawed = [](double yaw) {
    auto b = body_at(1, 1, 1);
    b.qz = static_cast<float>(std::sin(yaw / 2));
    b.qw = static_cast<float>(std::cos(yaw / 2));
    return b;
  };
  h.frame(0.00, 1, 1.00, {yawed(M_PI - 0.01)});
  h.frame(0.01, 2, 1.01, {yawed(-M_PI + 0.01)});  // +0.02 rad in 10 ms across the wrap
  ASSERT_EQ(h.states.size(), 2u);
  EXPECT_NEAR(h.states[1].twist().twist().angular().z(), 2.0, 0.01);
}

// A wrong up axis is not only reported (once it has lasted 1 s): no state of the implausible
// pose is published at all (they would steer the UAV in the wrong frame), until the body is
// level again. Mutations checked: publishing on (the behaviour before the withholding) fails
// the count; withholding only once reported publishes the first second's 67 states.
TEST(NatNetClientNode, StatesInAWrongUpAxisAreWithheldUntilTheBodyIsLevelAgain) {
  Harness z;
  z.server_info(0.0);
  for (int k = 1; k <= 100; ++k) z.frame(0.015 * k, k, 0.015 * k, {body_at(1.0f, 1.5f, -2.0f)});  // 1.5 s
  const std::size_t published = z.states.size();
  EXPECT_EQ(published, 0u) << "no state of a pose under the floor";
  EXPECT_EQ(z.node.counters().withheld, 100u);
  ASSERT_GE(z.faults.count(DeviceFault::WrongUpAxis), 1u);
  EXPECT_GT(z.faults.all.front().t, 1.0) << "reported once it has lasted 1 s";
  z.frame(1.6, 101, 1.6, {body_at(1.0f, 1.5f, 1.0f)});
  EXPECT_EQ(z.states.size(), published + 1) << "level again: published";
  EXPECT_EQ(z.faults.count(DeviceFault::WrongUpAxis, /*cleared=*/true), 1u);
}

TEST(NatNetClientNode, AnAbsentBodyIsReportedWithTheBodiesPresent) {
  Harness h;
  h.server_info(0.0);
  for (int k = 1; k <= 150; ++k) {
    h.node.tick(0.01 * k);
    h.frame(0.01 * k, k, 0.01 * k, {body_at(0, 0, 1, 2), body_at(0, 0, 1, 7)});
  }
  EXPECT_TRUE(h.states.empty());
  ASSERT_GE(h.faults.count(DeviceFault::ItemAbsent), 1u);
  EXPECT_NE(h.faults.all.back().text.find("bodies present: 2 7"), std::string::npos) << h.faults.all.back().text;
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
}

TEST(NatNetClientNode, NoServerAndASilentServerAreToldApart) {
  Harness none;
  for (int k = 0; k <= 15; ++k) none.node.tick(0.1 * k);
  EXPECT_GE(none.faults.count(DeviceFault::NoAnswer), 1u);
  EXPECT_GE(none.sent(0), 2u) << "CONNECT repeated every second";

  Harness quiet;
  quiet.node.tick(0.0);
  quiet.server_info(0.05);
  for (int k = 1; k <= 15; ++k) quiet.node.tick(0.1 * k);
  EXPECT_EQ(quiet.faults.count(DeviceFault::NoAnswer), 0u);
  ASSERT_GE(quiet.faults.count(DeviceFault::NoData), 1u);
  EXPECT_NE(quiet.faults.all.back().text.find("answers but streams no frames"), std::string::npos);
}

TEST(NatNetClientNode, AfterALossTheVersionIsLearnedAgainFromTheNextServer) {
  Harness h;
  h.node.tick(0.0);
  h.server_info(0.01, 3, 0);
  for (int k = 1; k <= 10; ++k) h.frame(0.01 * k, k, 0.01 * k, {body_at(1, 1, 1)});
  EXPECT_EQ(h.states.size(), 10u);
  for (int k = 1; k <= 20; ++k) h.node.tick(0.1 + 0.1 * k);  // silent for 2 s
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  EXPECT_GE(h.sent(0), 2u) << "reconnecting";
  // A 4.1 server streams before its server info: its frames wait for the version.
  h.major = 4;
  h.minor = 1;
  h.frame(2.2, 1, 0.01, {body_at(2, 2, 1)});
  EXPECT_EQ(h.node.counters().before_version, 1u);
  EXPECT_EQ(h.states.size(), 10u);
  h.server_info(2.21, 4, 1);
  h.frame(2.22, 2, 0.02, {body_at(2, 2, 1)}, /*command_socket=*/true);
  ASSERT_EQ(h.states.size(), 11u) << "4.1 frames parsed once the version is known, counting from 2 again";
  EXPECT_NEAR(h.states.back().pose().pose().position().x(), 2.0, 1e-6);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
  EXPECT_EQ(h.node.counters().on_command_socket, 1u);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 0u);
}

TEST(NatNetClientNode, AnUnsupportedVersionIsRefusedByNameAndMalformedFramesAreCounted) {
  Harness h;
  h.server_info(0.0, 9, 0);
  EXPECT_EQ(h.faults.count(DeviceFault::UnsupportedVersion), 1u);
  h.major = 3;  // whatever it sends is not parsed
  h.frame(0.01, 1, 0.01, {body_at(1, 1, 1)});
  EXPECT_TRUE(h.states.empty());
  EXPECT_EQ(h.faults.count(DeviceFault::UnsupportedVersion), 2u);

  Harness m;
  m.server_info(0.0);
  dev::MocapFrame f;
  f.number = 1;
  f.bodies = {body_at(1, 1, 1)};
  auto p = dev::natnet_frame(f, 3, 0);
  p.resize(p.size() / 2);  // truncated
  m.node.on_packet(p.data(), p.size(), 0.01, false);
  EXPECT_EQ(m.faults.count(DeviceFault::MalformedData), 1u);
  EXPECT_TRUE(m.states.empty());
}

TEST(NatNetClientNode, BadSettingsAreRefused) {
  const drv::NatNetClientNode::Outputs none{};
  drv::NatNetClientNode::Config c;
  c.velocity_alpha = 0;
  EXPECT_THROW(drv::NatNetClientNode(c, none, bilateral::nodes::stamp_from_seconds, 0), std::invalid_argument);
  c = {};
  c.timeout_s = 0;
  EXPECT_THROW(drv::NatNetClientNode(c, none, bilateral::nodes::stamp_from_seconds, 0), std::invalid_argument);
}

// The link between Motive and the driver, impaired one way at a time (lossy_link.hpp), on a 3 s
// stream at 100 Hz of a body moving +x at 0.5 m/s; the harness answers every NAT_CONNECT with the
// server info, as Motive does. What each impairment must do, as documented (docs/hardware.md):
TEST(NatNetClientNode, OverALossyLinkEachImpairmentHasItsDocumentedEffect) {
  using namespace drv::test;
  for (Impairment imp : every_impairment()) {
    SCOPED_TRACE(name(imp));
    Harness h;
    std::vector<Datagram> sent;
    for (int k = 0; k < 300; ++k) {
      dev::MocapFrame f;
      f.number = k + 1;
      f.timestamp_s = 0.01 * k;
      f.bodies = {body_at(0.005f * static_cast<float>(k), 0, 1)};
      sent.push_back({0.01 * k + 0.002, dev::natnet_frame(f, 3, 0)});
    }
    const auto got = through_link(sent, imp);
    std::size_t next = 0, connects = 0;
    bool backwards = false;
    double last_x = -1, back_at = -1;
    for (double t = 0; t < 3.2; t += 0.001) {
      h.node.tick(t);
      if (h.sent(0) > connects) {  // Motive answers the connect
        connects = h.sent(0);
        h.server_info(t);
      }
      for (; next < got.size() && got[next].t <= t; ++next) {
        const std::size_t before = h.states.size();
        h.node.on_packet(got[next].bytes.data(), got[next].bytes.size(), t, false);
        if (h.states.size() == before) continue;
        const double x = h.states.back().pose().pose().position().x();
        backwards |= x < last_x;
        last_x = x;
        if (back_at < 0 && t > 2.5) back_at = t;
      }
    }
    const auto& c = h.node.counters();
    EXPECT_FALSE(backwards) << "never an older state after a newer one";
    switch (imp) {
      case Impairment::DropOne:
        EXPECT_EQ(c.published, 299u);
        EXPECT_EQ(c.gaps, 1u) << "the lost frame is counted";
        break;
      case Impairment::DropEvery:
        EXPECT_EQ(c.published, 270u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u) << "a lossy stream is not a lost one";
        break;
      case Impairment::Delay:
        EXPECT_EQ(c.published, 300u);
        EXPECT_NEAR(h.states.back().twist().twist().linear().x(), 0.5, 0.01) << "Motive's clock, not arrival";
        break;
      case Impairment::Duplicate:
        EXPECT_EQ(c.published, 300u) << "each frame once";
        EXPECT_EQ(h.node.stats_json().find("\"out_of_order\":30,") != std::string::npos, true) << h.node.stats_json();
        break;
      case Impairment::Reorder:
        EXPECT_EQ(c.published, 271u) << "29 overtaken frames (the last has no successor) are stale: dropped";
        break;
      case Impairment::Silence:
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u) << "lost once";
        EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u) << "and back once";
        EXPECT_GT(back_at, 0);
        EXPECT_LT(back_at, 2.5 + 0.05) << "states again within 50 ms of the link's return";
        EXPECT_GE(c.published, 295u - 150u);
        break;
    }
  }
}

// Motive restarted: 0.4 s without frames (under the 1 s timeout), then frame numbers from 1
// again. States are back within three frames (SequenceFilter's rising run), with no velocity
// across the restart.
TEST(NatNetClientNode, ARestartedMotiveIsBackWithinThreeFrames) {
  drv::NatNetClientNode::Config cfg;
  cfg.velocity_alpha = 1.0;
  Harness h(cfg);
  h.server_info(0.0);
  for (int k = 0; k < 200; ++k) h.frame(0.01 * k, k + 1, 0.01 * k, {body_at(0.005f * static_cast<float>(k), 0, 1)});
  const std::size_t before = h.states.size();
  for (int k = 0; k < 20; ++k) h.frame(2.4 + 0.01 * k, k + 1, 0.01 * k, {body_at(2.0f, 0, 1)});
  EXPECT_EQ(h.states.size() - before, 18u) << "two frames to see the restart, then every frame";
  EXPECT_NEAR(h.states[before].twist().twist().linear().x(), 0.0, 1e-9) << "no velocity across the restart";
}

// The receive turn with two real loopback sockets: a frame on the command socket is delivered at
// once, not after the data port's wait (300 ms here, to tell the two apart on a loaded machine).
// Mutation checked: polling the command socket, then blocking on the data port (the previous
// loop) takes the full 300 ms.
TEST(NatNetReceiveTurn, AFrameOnTheCommandSocketIsDeliveredWithoutWaitingForTheDataPort) {
  namespace pr = bilateral::protocols;
  Harness h;
  h.server_info(0.0);
  pr::UdpSocket cmd("127.0.0.1", 0), data("127.0.0.1", 0), motive("127.0.0.1", 0);
  dev::MocapFrame f;
  f.number = 1;
  f.bodies = {body_at(1, 2, 1)};
  const auto bytes = dev::natnet_frame(f, 3, 0);
  motive.send_to(pr::UdpSocket::address("127.0.0.1", cmd.local_port()), bytes.data(), bytes.size());
  std::vector<uint8_t> buf(65536);
  const auto start = std::chrono::steady_clock::now();
  int delivered = 0;
  while (delivered == 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(2))
    delivered = drv::natnet_receive_turn(
        h.node, cmd, data, 300, [] { return 0.01; }, buf);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(h.node.counters().on_command_socket, 1u);
  EXPECT_EQ(h.states.size(), 1u);
  EXPECT_LT(elapsed, 0.15) << "delivered without the data port's 300 ms wait";
}
