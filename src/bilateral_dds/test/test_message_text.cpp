// JSON/YAML conversion, ros2msg schemas, topic naming and QoS presets (no processes).
#include <gtest/gtest.h>

#include "bilateral_dds/contract.hpp"
#include "bilateral_dds/message_text.hpp"
#include "bilateral_dds/qos.hpp"
#include "bilateral_msgs/testing/fill.hpp"

namespace bd = bilateral::dds;

TEST(MessageText, JsonThenYamlRoundTripsEveryTypeExactly) {
  int n = 0;
  bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
    using T = typename decltype(tag)::type;
    const T original = bilateral::test::filled<T>(++n);
    T parsed{};
    bd::from_yaml_text(bd::to_json(original), parsed);
    EXPECT_TRUE(parsed == original) << bilateral_msgs_reflection::Reflect<T>::ros_name << ": " << bd::to_json(original)
                                    << " vs " << bd::to_json(parsed);
  });
  EXPECT_EQ(n, 50)
      << "26 message types of the contract and ROS 2 standard, 24 of the ROS 2 graph and parameter services";
}

TEST(MessageText, JsonOfAPointStampedIsExact) {
  geometry_msgs::msg::PointStamped p;
  p.header().frame_id("map");
  p.header().stamp().sec(3);
  p.point().x(0.1);
  p.point().y(-2.5);
  EXPECT_EQ(bd::to_json(p),
            "{\"header\":{\"stamp\":{\"sec\":3,\"nanosec\":0},\"frame_id\":\"map\"},"
            "\"point\":{\"x\":0.10000000000000001,\"y\":-2.5,\"z\":0}}");
}

TEST(MessageText, FixedArrayLengthIsEnforced) {
  geometry_msgs::msg::PoseWithCovariance p;
  EXPECT_THROW(bd::from_yaml_text("{covariance: [1, 2, 3]}", p), bd::MessageFormatError);
  try {
    bd::from_yaml_text("{covariance: [1, 2, 3]}", p);
  } catch (const bd::MessageFormatError& e) {
    EXPECT_STREQ(e.what(), "covariance: expected exactly 36 elements, got 3");
  }
}

TEST(MessageText, Ros2msgSchemaHasDependenciesInRosbagForm) {
  const std::string s = bd::ros2msg_schema("nav_msgs/msg/Path");
  EXPECT_EQ(s.rfind("std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n", 0), 0u) << s;
  const std::string sep = std::string(80, '=') + "\n";
  EXPECT_NE(s.find(sep + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"), std::string::npos);
  EXPECT_NE(s.find(sep + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"), std::string::npos);
  EXPECT_NE(s.find(sep + "MSG: geometry_msgs/Quaternion\n"), std::string::npos);
  EXPECT_EQ(s.find("/msg/"), std::string::npos) << "dependency names must not contain /msg/";
  // Each dependency exactly once: Header, Time, PoseStamped, Pose, Point, Quaternion.
  size_t blocks = 0;
  for (size_t pos = s.find("MSG: "); pos != std::string::npos; pos = s.find("MSG: ", pos + 1)) ++blocks;
  EXPECT_EQ(blocks, 6u);
  const std::string w = bd::ros2msg_schema("bilateral_msgs/msg/Warning");
  EXPECT_NE(w.find("uint8 HELP_REQUESTED_BLOCKED=1\n"), std::string::npos) << w;
}

TEST(Contract, TopicNamesFollowRos2ConventionUnderANamespace) {
  EXPECT_EQ(bd::dds_topic_name("", "/uav/state"), "rt/uav/state");
  EXPECT_EQ(bd::dds_topic_name("uav1", "/uav/state"), "rt/uav1/uav/state");
  EXPECT_EQ(bd::dds_topic_name("/team/uav1/", "uav/path"), "rt/team/uav1/uav/path");
  EXPECT_THROW(bd::normalize_namespace("bad ns"), std::invalid_argument);
  // The fleet's shared topic takes no namespace, as ROS 2 leaves an absolute name alone.
  EXPECT_EQ(bd::dds_topic_name("/uav1", "/fleet/position"), "rt/fleet/position");
  EXPECT_TRUE(bd::fleet_wide_topic("fleet/position"));
  EXPECT_FALSE(bd::fleet_wide_topic("/uav/state"));
  ASSERT_EQ(bd::contract_topics().size(), 20u);
  const auto* state = bd::find_contract_topic("uav/state");
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state->type, "nav_msgs/msg/Odometry");
  EXPECT_EQ(state->qos, bd::QosClass::StateStream);
  EXPECT_EQ(bd::find_contract_topic("/nope"), nullptr);
}

TEST(Contract, EveryContractTypeHasGeneratedCode) {
  for (const auto& t : bd::contract_topics()) {
    bool found = false;
    bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
      using T = typename decltype(tag)::type;
      found = found || t.type == bilateral_msgs_reflection::Reflect<T>::ros_name;
    });
    EXPECT_TRUE(found) << t.type;
  }
}

TEST(Qos, PresetsMatchTheContract) {
  namespace fdds = eprosima::fastdds::dds;
  const auto state = bd::writer_qos(bd::QosClass::StateStream);
  EXPECT_EQ(state.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(state.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(state.history().depth, 1);
  EXPECT_EQ(state.deadline().period.seconds, 0);
  EXPECT_EQ(state.deadline().period.nanosec, 100000000u);
  const auto latched = bd::writer_qos(bd::QosClass::Latched);
  EXPECT_EQ(latched.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(latched.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(latched.history().depth, 1);
  EXPECT_EQ(latched.reliable_writer_qos().times.heartbeatPeriod.nanosec, 50000000u);  // docs/dds.md
  const auto gestures = bd::reader_qos(bd::QosClass::EventKeepAll);
  EXPECT_EQ(gestures.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(gestures.resource_limits().max_samples, 256);
  EXPECT_EQ(bd::qos_class_from_string("latched"), bd::QosClass::Latched);
  EXPECT_THROW(bd::qos_class_from_string("fast"), std::invalid_argument);
}
