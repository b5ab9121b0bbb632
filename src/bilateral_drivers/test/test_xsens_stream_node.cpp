// XsensStreamNode without a socket, DDS or a clock. The datagrams come from the device side
// (bilateral_device_emulation, written from the MVN real-time network streaming protocol
// specification and pinned to hand-written bytes in test_wire_golden), never from the parser
// under test; the expected map positions are computed here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bilateral_device_emulation/mvn_streamer.hpp"
#include "bilateral_drivers/xsens_stream_node.hpp"
#include "fault_recorder.hpp"
#include "lossy_link.hpp"

namespace drv = bilateral::drivers;
namespace dev = bilateral::device_side;
using bilateral::protocols::DeviceFault;

namespace {

constexpr int kHand = 11;  // MVN's right hand in the 23-segment model

/// 23 body segments at distinct places; the right hand at `hand`, rotated by `hand_yaw`.
std::vector<dev::MvnSegmentPose> body(double hx, double hy, double hz, double hand_yaw = 0) {
  std::vector<dev::MvnSegmentPose> s;
  for (int id = 1; id <= 23; ++id) {
    dev::MvnSegmentPose p;
    p.segment_id = id;
    p.x = 0.01 * id;
    p.y = -0.02 * id;
    p.z = 1.0;
    if (id == kHand) {
      p.x = hx;
      p.y = hy;
      p.z = hz;
      p.qw = std::cos(hand_yaw / 2);
      p.qz = std::sin(hand_yaw / 2);
    }
    s.push_back(p);
  }
  return s;
}

struct Harness {
  std::vector<geometry_msgs::msg::PointStamped> hands;
  std::vector<geometry_msgs::msg::PoseStamped> poses;
  drv::test::FaultRecorder faults;  // before the node, which reports to it
  drv::XsensStreamNode node;

  explicit Harness(const drv::XsensStreamNode::Config& cfg = {})
      : node(cfg,
             {[this](const geometry_msgs::msg::PointStamped& h) { hands.push_back(h); },
              [this](const geometry_msgs::msg::PoseStamped& p) { poses.push_back(p); }, faults.outputs()},
             bilateral::nodes::stamp_from_seconds, 0.0) {}

  void send(const std::vector<std::vector<uint8_t>>& datagrams, double t) {
    for (const auto& d : datagrams) node.on_datagram(d.data(), d.size(), t);
    node.check(t);
  }
  void sample(int type, uint32_t number, const std::vector<dev::MvnSegmentPose>& segments, double t,
              uint8_t character = 0, std::size_t max_bytes = 1500) {
    dev::MvnStreamSettings s;
    s.message_type = type;
    s.character = character;
    s.max_datagram_bytes = max_bytes;
    send(dev::mvn_pose_datagrams(s, number, static_cast<uint32_t>(1000 * t), segments), t);
  }
};

}  // namespace

TEST(XsensStreamNode, TheHandGoesIntoTheMapFrameByUnitOffsetAndYaw) {
  drv::XsensStreamNode::Config cfg;
  cfg.unit = drv::XsensStreamNode::Unit::Centimetres;  // a type 02 stream in cm, as the document says
  cfg.yaw = M_PI / 2;
  cfg.offset_x = 3;
  cfg.offset_y = 4;
  Harness h(cfg);
  h.sample(2, 1, body(100.0, 200.0, 150.0), 0.01);
  ASSERT_EQ(h.hands.size(), 1u);
  // in metres (1, 2, 1.5); rotated by 90 degrees: (-2, 1); shifted: (1, 5).
  EXPECT_NEAR(h.hands[0].point().x(), 1.0, 1e-5);
  EXPECT_NEAR(h.hands[0].point().y(), 5.0, 1e-5);
  EXPECT_NEAR(h.hands[0].point().z(), 1.5, 1e-5);
  EXPECT_EQ(h.hands[0].header().frame_id(), "map");
  EXPECT_EQ(h.hands[0].header().stamp().nanosec(), 10000000u);
  // Type 02 carries the orientation: the hand's own 30 degrees plus the frame's 90.
  ASSERT_EQ(h.poses.size(), 1u);
  const auto& q = h.poses[0].pose().orientation();
  const double yaw = 2 * std::atan2(q.z(), q.w());
  EXPECT_NEAR(yaw, M_PI / 2, 1e-5);
}

TEST(XsensStreamNode, EulerQuaternionAndPointTypesGiveTheSameHand) {
  for (int type : {1, 2, 3}) {
    Harness h;
    h.sample(type, 1, body(0.4, -0.7, 1.2, 0.3), 0.01);
    ASSERT_EQ(h.hands.size(), 1u) << "type " << type;
    EXPECT_NEAR(h.hands[0].point().x(), 0.4, 1e-4) << "type " << type;
    EXPECT_NEAR(h.hands[0].point().y(), -0.7, 1e-4) << "type " << type << " (Y-up types turned Z-up)";
    EXPECT_NEAR(h.hands[0].point().z(), 1.2, 1e-4) << "type " << type;
    EXPECT_EQ(h.poses.size(), type == 3 ? 0u : 1u) << "type 03 carries no orientation";
  }
}

TEST(XsensStreamNode, ASplitSampleIsPublishedOnceWhenItsLastPartArrives) {
  Harness h;
  dev::MvnStreamSettings s;
  s.max_datagram_bytes = 200;  // a few segments per datagram
  const auto parts = dev::mvn_pose_datagrams(s, 7, 10, body(0.5, 0.5, 1.0));
  ASSERT_GT(parts.size(), 2u);
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) h.node.on_datagram(parts[k].data(), parts[k].size(), 0.01);
  EXPECT_TRUE(h.hands.empty());
  h.node.on_datagram(parts.back().data(), parts.back().size(), 0.01);
  ASSERT_EQ(h.hands.size(), 1u);
  EXPECT_NEAR(h.hands[0].point().x(), 0.5, 1e-5);
  EXPECT_EQ(h.node.counters().samples, 1u);
  EXPECT_EQ(h.node.counters().datagrams, parts.size());
}

TEST(XsensStreamNode, AnOlderSampleAfterANewerOneIsDropped) {
  Harness h;
  h.sample(2, 10, body(1, 0, 1), 0.01);
  h.sample(2, 9, body(2, 0, 1), 0.02);
  h.sample(2, 11, body(3, 0, 1), 0.03);
  ASSERT_EQ(h.hands.size(), 2u);
  EXPECT_NEAR(h.hands[1].point().x(), 3.0, 1e-5);
  EXPECT_NE(h.node.stats_json().find("\"out_of_order\":1"), std::string::npos) << h.node.stats_json();
}

TEST(XsensStreamNode, OtherCharactersAreIgnoredAndTheOperatorsAbsenceIsReportedWithTheOnesSeen) {
  drv::XsensStreamNode::Config cfg;
  cfg.character = 0;
  Harness h(cfg);
  for (int k = 1; k <= 15; ++k) h.sample(2, static_cast<uint32_t>(k), body(1, 1, 1), 0.1 * k, /*character=*/1);
  EXPECT_TRUE(h.hands.empty());
  EXPECT_EQ(h.node.counters().other_character, 15u);
  ASSERT_GE(h.faults.count(DeviceFault::ItemAbsent), 1u);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u) << "datagrams arrive: the port is not silent";
  for (const auto& f : h.faults.all) {
    if (f.fault == DeviceFault::ItemAbsent) {
      EXPECT_NE(f.text.find("characters seen: 1)"), std::string::npos) << f.text;
    }
  }
}

TEST(XsensStreamNode, NonPoseTypesAreSkippedAsNotUsedNotMalformed) {
  Harness h;
  const auto meta = dev::mvn_meta_datagram(0, 1, "operator");
  const auto code = dev::mvn_time_code_datagram(0, 1, 12345);
  h.send({meta, code}, 0.01);
  EXPECT_EQ(h.node.counters().not_used, 2u);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 0u);
  const std::vector<uint8_t> junk = {'M', 'X', 'T', 'P', '9', '9', 0, 0};
  h.send({junk}, 0.02);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 1u);
  EXPECT_TRUE(h.hands.empty());
}

TEST(XsensStreamNode, ASilentPortIsLostOnceAndClearedWhenTheHandIsBack) {
  Harness h;
  for (int k = 1; k <= 10; ++k) h.node.check(0.1 * k);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u) << "not before the timeout";
  for (int k = 11; k <= 30; ++k) h.node.check(0.1 * k);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  h.sample(2, 1, body(1, 1, 1), 3.05);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
  EXPECT_EQ(h.hands.size(), 1u);
  // After the loss the stream may restart its sample counter anywhere: a lower number is accepted.
  for (int k = 1; k <= 20; ++k) h.node.check(3.05 + 0.1 * k);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 2u);
  h.sample(2, 1, body(2, 1, 1), 6.0);
  EXPECT_EQ(h.hands.size(), 2u);
  EXPECT_FALSE(drv::XsensStreamNode::parse_unit("mm").has_value());
  EXPECT_EQ(drv::XsensStreamNode::parse_unit("cm"), drv::XsensStreamNode::Unit::Centimetres);
}

// The unit per pose type, as Xsens's own sample parser reads MVN Studio's stream (its
// EULERPOSITIONSCALE = 100 divides types 01 and 03, not 02): the same hand from all three
// types, which the device side writes as MVN Studio does (02 in m, 01 and 03 in cm).
TEST(XsensStreamNode, PerTypeUnitsReadEveryPoseTypeAsTheSameHand) {
  using U = drv::XsensStreamNode::Unit;
  EXPECT_EQ(drv::XsensStreamNode::metres_per_unit(U::PerType, 2), 1.0);
  EXPECT_EQ(drv::XsensStreamNode::metres_per_unit(U::PerType, 1), 0.01);
  EXPECT_EQ(drv::XsensStreamNode::metres_per_unit(U::PerType, 3), 0.01);
  EXPECT_EQ(drv::XsensStreamNode::metres_per_unit(U::Metres, 1), 1.0);
  EXPECT_EQ(drv::XsensStreamNode::metres_per_unit(U::Centimetres, 2), 0.01);
}

// MVN Studio stopped and started again 0.4 s later: its sample counter starts from 0, far below
// the first stream's 600 but inside the 1000-sample restart window. The hand is back within 3
// samples (50 ms at 60 Hz), not after as many samples as the first stream ran. Mutation checked:
// the window-only filter (the previous one) publishes nothing of the second stream here.
TEST(XsensStreamNode, ARestartedStreamIsBackWithinThreeSamples) {
  Harness h;
  for (uint32_t k = 0; k < 600; ++k) h.sample(2, k, body(0.5, 0.2, 1.1), k / 60.0);
  const std::size_t before = h.hands.size();
  for (uint32_t k = 0; k < 60; ++k) h.sample(2, k, body(0.5, 0.2, 1.1), 10.4 + k / 60.0);  // 1 s of the new stream
  EXPECT_GE(h.hands.size() - before, 58u) << "at most 2 samples lost to the restart";
}

// A type 02 stream in cm (as the protocol document says) read per type (02 in m, as Xsens's own
// parser reads it) puts the hand 150 m up: reported as implausible, naming the fix, and not
// published. Mutation checked: without the check the 150 m hand is published.
TEST(XsensStreamNode, AHandTensOfMetresAwayIsReportedAndNotPublished) {
  Harness h;
  for (uint32_t k = 0; k < 10; ++k) h.sample(2, k, body(50, 20, 150), 0.1 * k);  // cm, read as m
  EXPECT_TRUE(h.hands.empty());
  EXPECT_EQ(h.node.counters().implausible, 10u);
  ASSERT_GE(h.faults.count(DeviceFault::ImplausibleValue), 1u);
  EXPECT_NE(h.faults.all.back().text.find("--unit cm"), std::string::npos) << h.faults.all.back().text;
  drv::XsensStreamNode::Config cm;
  cm.unit = drv::XsensStreamNode::Unit::Centimetres;
  Harness right(cm);
  right.sample(2, 0, body(50, 20, 150), 0.0);
  ASSERT_EQ(right.hands.size(), 1u);
  EXPECT_NEAR(right.hands[0].point().z(), 1.5, 1e-6);
  EXPECT_EQ(right.faults.count(DeviceFault::ImplausibleValue), 0u);
}

// The other direction: a stream in metres read as centimetres (--unit cm, or a type 01/03 stream
// MVN Studio sent in m) shrinks a 1.7 m person to 1.7 cm: its hand is near the origin, so only
// the body's span tells. Reported as implausible, naming the fix, and not published; read in
// metres the same samples are published. Mutation checked: without the span check the 1.7 cm
// body's hand is published (10 hands).
TEST(XsensStreamNode, AWholeBodyAFewCentimetresTallIsAMetreStreamReadAsCentimetres) {
  std::vector<dev::MvnSegmentPose> person;  // feet at 0, head at 1.7 m, arms 0.8 m out
  for (int id = 1; id <= 23; ++id) {
    dev::MvnSegmentPose p;
    p.segment_id = id;
    p.x = id == kHand ? 0.8 : 0.0;
    p.y = 0.1;
    p.z = 1.7 * (id - 1) / 22.0;
    person.push_back(p);
  }
  drv::XsensStreamNode::Config cm;
  cm.unit = drv::XsensStreamNode::Unit::Centimetres;
  Harness wrong(cm);
  for (uint32_t k = 0; k < 10; ++k) wrong.sample(2, k, person, 0.1 * k);
  EXPECT_TRUE(wrong.hands.empty());
  EXPECT_EQ(wrong.node.counters().implausible, 10u);
  ASSERT_GE(wrong.faults.count(DeviceFault::ImplausibleValue), 1u);
  EXPECT_NE(wrong.faults.all.back().text.find("--unit m"), std::string::npos) << wrong.faults.all.back().text;
  Harness right;  // per type: 02 in metres
  for (uint32_t k = 0; k < 10; ++k) right.sample(2, k, person, 0.1 * k);
  ASSERT_EQ(right.hands.size(), 10u);
  EXPECT_NEAR(right.hands[0].point().x(), 0.8, 1e-6);
  EXPECT_EQ(right.faults.count(DeviceFault::ImplausibleValue), 0u);
}

TEST(XsensStreamNode, BadSettingsAreRefused) {
  const drv::XsensStreamNode::Outputs none{};
  drv::XsensStreamNode::Config c;
  c.character = 256;
  EXPECT_THROW(drv::XsensStreamNode(c, none, bilateral::nodes::stamp_from_seconds, 0), std::invalid_argument);
  c = {};
  c.timeout_s = 0;
  EXPECT_THROW(drv::XsensStreamNode(c, none, bilateral::nodes::stamp_from_seconds, 0), std::invalid_argument);
}

// The link between MVN Studio and the driver, impaired one way at a time (lossy_link.hpp), on a
// 3 s stream at 60 Hz of the hand moving +x at 0.3 m/s. What each impairment must do:
TEST(XsensStreamNode, OverALossyLinkEachImpairmentHasItsDocumentedEffect) {
  using namespace drv::test;
  for (Impairment imp : every_impairment()) {
    SCOPED_TRACE(name(imp));
    Harness h;
    std::vector<Datagram> sent;
    dev::MvnStreamSettings st;
    st.message_type = 2;
    for (uint32_t k = 0; k < 180; ++k) {
      const double t = k / 60.0;
      for (auto& d : dev::mvn_pose_datagrams(st, k, static_cast<uint32_t>(1000 * t), body(0.005 * k, 0.2, 1.1)))
        sent.push_back({t, d});
    }
    const auto got = through_link(sent, imp);
    std::size_t next = 0;
    bool backwards = false;
    double last_x = -1, back_at = -1;
    for (double t = 0; t < 3.2; t += 0.005) {
      for (; next < got.size() && got[next].t <= t; ++next) {
        const std::size_t before = h.hands.size();
        h.node.on_datagram(got[next].bytes.data(), got[next].bytes.size(), t);
        if (h.hands.size() == before) continue;
        backwards |= h.hands.back().point().x() < last_x;
        last_x = h.hands.back().point().x();
        if (back_at < 0 && t > 2.5) back_at = t;
      }
      h.node.check(t);
    }
    const auto& c = h.node.counters();
    EXPECT_FALSE(backwards) << "never an older hand after a newer one";
    switch (imp) {
      case Impairment::DropOne:
        EXPECT_EQ(c.published, 179u);
        break;
      case Impairment::DropEvery:
        EXPECT_EQ(c.published, 162u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
        break;
      case Impairment::Delay:
        EXPECT_EQ(c.published, 180u);
        break;
      case Impairment::Duplicate:
        EXPECT_EQ(c.published, 180u) << "each sample once";
        EXPECT_NE(h.node.stats_json().find("\"out_of_order\":18,"), std::string::npos) << h.node.stats_json();
        break;
      case Impairment::Reorder:
        EXPECT_EQ(c.published, 163u) << "17 overtaken samples (the last has no successor) are stale: dropped";
        EXPECT_EQ(h.node.stats_json().find("\"restarts\":0") != std::string::npos, true) << h.node.stats_json();
        break;
      case Impairment::Silence:
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
        EXPECT_GT(back_at, 0);
        EXPECT_LT(back_at, 2.5 + 0.05) << "the hand again within 50 ms of the link's return";
        break;
    }
  }
}
