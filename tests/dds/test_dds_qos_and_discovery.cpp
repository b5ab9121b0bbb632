// Latched late joiners, incompatible-QoS reporting and the localhost-only default profile.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "bilateral_dds/pubsub.hpp"
#include "child_process.hpp"
#include "wait_until.hpp"

namespace bd = bilateral::dds;
namespace fdds = eprosima::fastdds::dds;
using bilateral::test::wait_until;
using namespace std::chrono_literals;

namespace {
bd::NodeOptions options(const std::string& name) {
  bd::NodeOptions o;
  o.name = name;
  return o;
}
}  // namespace

TEST(DdsLatched, LateJoinerInAnotherProcessReceivesTheLatchedSafetyDistance) {
  // A separate process publishes r_s once and keeps its writer alive; we join afterwards.
  bilateral::test::ChildProcess pub(
      {BILATERAL_TOPIC, "pub", "/uav/safety_distance",
       "{r_s: 0.43, r_i: 0.31, r_o: 0.62, level: 4, level_count: 12, source: 1, set_by: late_test}", "--wait-match",
       "0", "--keep-alive", "20"},
      bilateral::test::temp_path("latched_pub.log"));
  // The sample is written before we exist: another process has received it.
  {
    bilateral::test::ChildProcess first(
        {BILATERAL_TOPIC, "echo", "/uav/safety_distance", "--count", "1", "--timeout", "10"},
        bilateral::test::temp_path("latched_first.log"));
    ASSERT_EQ(first.wait(15), 0) << "the publisher wrote its sample";
  }
  ASSERT_TRUE(pub.running()) << pub.log();
  bd::Node node(options("late_joiner"));
  std::atomic<int> count{0};
  std::atomic<double> r_s{0};
  bd::Subscriber<bilateral_msgs::msg::SafetyDistance> sub(node, bd::topics::kSafetyDistance,
                                                          [&](const bilateral_msgs::msg::SafetyDistance& m) {
                                                            r_s = m.r_s();
                                                            ++count;
                                                          });
  ASSERT_TRUE(wait_until([&] { return count.load() > 0; }, 5000ms)) << "latched sample never arrived";
  EXPECT_DOUBLE_EQ(r_s.load(), 0.43);
  EXPECT_EQ(count.load(), 1) << "keep-last 1: exactly the one stored sample";
  pub.stop();
}

TEST(DdsQos, BestEffortWriterAndReliableReaderAreReportedIncompatibleOnBothSides) {
  bd::Node a(options("qos_writer"));
  bd::Node b(options("qos_reader"));
  bd::Publisher<geometry_msgs::msg::Twist> writer(a, "/qos_test", bd::QosClass::CommandStream);
  std::atomic<int> got{0};
  bd::Subscriber<geometry_msgs::msg::Twist> reader(b, "/qos_test", bd::QosClass::Event,
                                                   [&](const geometry_msgs::msg::Twist&) { ++got; });
  ASSERT_TRUE(wait_until([&] { return reader.counters().incompatible_qos > 0; }, 5000ms));
  ASSERT_TRUE(wait_until([&] { return writer.counters().incompatible_qos > 0; }, 5000ms));
  // RELIABILITY_QOS_POLICY_ID = 11 in the DDS spec and in Fast DDS.
  EXPECT_EQ(reader.counters().last_incompatible_policy.load(), 11);
  EXPECT_EQ(writer.counters().last_incompatible_policy.load(), 11);
  EXPECT_EQ(reader.counters().matched.load(), 0u);
  writer.publish(geometry_msgs::msg::Twist{});
  EXPECT_FALSE(wait_until([&] { return got.load() > 0; }, 500ms)) << "nothing crosses an incompatible pair";
}

TEST(DdsQos, ReliableWriterMatchesBestEffortReader) {
  bd::Node a(options("qos_writer2"));
  bd::Node b(options("qos_reader2"));
  bd::Publisher<geometry_msgs::msg::Twist> writer(a, "/qos_test2", bd::QosClass::Event);
  bd::Subscriber<geometry_msgs::msg::Twist> reader(b, "/qos_test2", bd::QosClass::CommandStream,
                                                   [](const geometry_msgs::msg::Twist&) {});
  EXPECT_TRUE(wait_until([&] { return reader.counters().matched > 0; }, 5000ms));
  EXPECT_EQ(reader.counters().incompatible_qos.load(), 0u);
}

TEST(DdsQos, StateReaderMatchesAWriterThatOffersNoDeadline) {
  // A ROS 2 tool's writer offers no deadline and no liveliness lease: our readers must match it.
  bd::Node a(options("plain_writer"));
  bd::Node b(options("state_reader"));
  bd::Publisher<nav_msgs::msg::Odometry> writer(a, "/qos_test3", bd::QosClass::Event);
  bd::Subscriber<nav_msgs::msg::Odometry> reader(b, "/qos_test3", bd::QosClass::StateStream,
                                                 [](const nav_msgs::msg::Odometry&) {});
  EXPECT_TRUE(wait_until([&] { return reader.counters().matched > 0; }, 5000ms));
  EXPECT_EQ(reader.counters().incompatible_qos.load(), 0u);
}

TEST(DdsQos, SilentStateWriterTriggersReaderDeadlineMissedWhenRequested) {
  bd::Node a(options("deadline_writer"));
  auto ob = options("deadline_reader");
  ob.timing.reader_deadlines = true;
  bd::Node b(ob);
  bd::Publisher<nav_msgs::msg::Odometry> writer(a, "/deadline_test", bd::QosClass::StateStream);
  std::atomic<int> missed{0};
  bd::Subscriber<nav_msgs::msg::Odometry> reader(b, "/deadline_test", bd::QosClass::StateStream,
                                                 [](const nav_msgs::msg::Odometry&) {});
  reader.on_deadline_missed([&] { ++missed; });
  // Both sides matched: a best-effort sample written before the writer knows the reader is lost,
  // and the reader's deadline only runs from its first sample (seen once in CI).
  ASSERT_TRUE(wait_until([&] { return reader.counters().matched > 0 && writer.counters().matched > 0; }, 5000ms));
  // Best-effort: repeat until the first sample is in (bounded), then fall silent.
  ASSERT_TRUE(wait_until(
      [&] {
        if (reader.counters().samples > 0) return true;
        writer.publish(nav_msgs::msg::Odometry{});
        return false;
      },
      3000ms))
      << "the first sample arrives";
  // 100 ms deadline: after 600 ms of silence at least a few misses must be reported.
  ASSERT_TRUE(wait_until([&] { return missed.load() >= 2; }, 3000ms));
  EXPECT_GE(reader.counters().deadline_missed.load(), 2u);
}

TEST(DdsValidation, SampleWithNaNIsRejectedAndCounted) {
  bd::Node a(options("nan_writer"));
  bd::Node b(options("nan_reader"));
  bd::Publisher<geometry_msgs::msg::PointStamped> writer(a, "/nan_test", bd::QosClass::Event);
  std::atomic<int> got{0};
  bd::Subscriber<geometry_msgs::msg::PointStamped> reader(b, "/nan_test", bd::QosClass::Event,
                                                          [&](const geometry_msgs::msg::PointStamped&) { ++got; });
  ASSERT_TRUE(wait_until([&] { return reader.counters().matched > 0 && writer.counters().matched > 0; }, 5000ms));
  geometry_msgs::msg::PointStamped bad;
  bad.point().y(std::nan(""));
  geometry_msgs::msg::PointStamped good;
  good.point().x(1.0);
  writer.publish(bad);
  writer.publish(good);
  ASSERT_TRUE(wait_until([&] { return got.load() == 1 && reader.counters().rejected == 1; }, 3000ms));
  EXPECT_EQ(bd::find_non_finite(bad), "point.y");
}

namespace {
class DiscoveryRecorder : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    if (info.info.m_participantName.to_string() != "multicast_probe_target") return;
    multicast_locators = info.info.metatraffic_locators.multicast.size() + info.info.default_locators.multicast.size();
    unicast_locators = info.info.metatraffic_locators.unicast.size();
    bool loopback = true;
    for (const auto& l : info.info.metatraffic_locators.unicast) {
      loopback = loopback && eprosima::fastrtps::rtps::IPLocator::toIPv4string(l) == "127.0.0.1";
    }
    for (const auto& l : info.info.default_locators.unicast) {
      loopback = loopback && eprosima::fastrtps::rtps::IPLocator::toIPv4string(l) == "127.0.0.1";
    }
    all_loopback = loopback;
    discovered = true;
  }
  std::atomic<bool> discovered{false};
  std::atomic<size_t> multicast_locators{99};
  std::atomic<size_t> unicast_locators{0};
  std::atomic<bool> all_loopback{false};
};
}  // namespace

TEST(DdsProfile, DefaultProfileAnnouncesNoMulticastAndOnlyLoopbackLocators) {
  bd::Node target(options("multicast_probe_target"));
  // What the participant announces is what its peers see: inspect it from a second participant.
  const auto& own = target.participant()->get_qos().wire_protocol();
  EXPECT_TRUE(own.builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(own.default_multicast_locator_list.empty());

  DiscoveryRecorder rec;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pqos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("localhost", pqos), ReturnCode_t::RETCODE_OK);
  pqos.name("multicast_probe_observer");
  auto* observer = factory->create_participant(bd::resolve_domain_id(-1), pqos, &rec);
  ASSERT_NE(observer, nullptr);
  const bool found = wait_until([&] { return rec.discovered.load(); }, 5000ms);
  factory->delete_participant(observer);
  ASSERT_TRUE(found);
  EXPECT_EQ(rec.multicast_locators.load(), 0u);
  EXPECT_GT(rec.unicast_locators.load(), 0u);
  EXPECT_TRUE(rec.all_loopback.load());
}
