// The recorder process on loopback: nothing lost on a reliable topic at nominal rates
// (published vs recorded), decoded values, latched topics recorded on joining, a clean close on
// SIGTERM and a readable prefix after SIGKILL.
#include <gtest/gtest.h>

#include <signal.h>

#include <thread>

#include "bilateral_dds/cdr.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_msgs/reflection.hpp"
#include "child_process.hpp"

namespace mcap = bilateral::mcap;
using bilateral::test::ChildProcess;
using bilateral::test::temp_path;

namespace {
template <class T>
T decode(const std::vector<uint8_t>& bytes) {
  T msg;
  EXPECT_TRUE(bilateral::dds::from_cdr(bytes, msg));
  return msg;
}
const mcap::Channel* channel(const mcap::ReadResult& r, const std::string& topic) {
  for (const auto& c : r.channels)
    if (c.topic == topic) return &c;
  return nullptr;
}
}  // namespace

TEST(Recorder, RecordsEveryReliableSampleAndClosesCleanly) {
  const std::string file = temp_path("rec.mcap");
  ChildProcess latched(
      {BILATERAL_TOPIC, "pub", "/uav/safety_distance", "{r_s: 0.45, r_i: 0.31, r_o: 0.62, level: 5, level_count: 12}",
       "--wait-match", "0", "--keep-alive", "30"},
      temp_path("latched.log"));
  // The latched value exists before the recorder joins: a reader has received it.
  ChildProcess probe({BILATERAL_TOPIC, "echo", "/uav/safety_distance", "--count", "1", "--timeout", "10"},
                     temp_path("latched_probe.log"));
  ASSERT_EQ(probe.wait(15), 0) << probe.log();
  ChildProcess rec({RECORDER, "--out", file, "--topics", "/operator/gesture,/uav/safety_distance"},
                   temp_path("rec.log"));
  // The publisher waits (--wait-match) until the recorder's reader matched it.
  ChildProcess pub(
      {BILATERAL_TOPIC, "pub", "/operator/gesture", "{gesture: 1, previous: 0, event_number: 77, source: test}",
       "--count", "500", "--rate", "200", "--wait-match", "5", "--keep-alive", "1"},
      temp_path("gestures.log"));
  ASSERT_EQ(pub.wait(30), 0) << pub.log();
  EXPECT_EQ(rec.stop(), 0) << rec.log();
  latched.stop();
  const auto r = mcap::read_file(file);
  ASSERT_TRUE(r.complete) << r.error;
  const auto* g = channel(r, "/operator/gesture");
  const auto* s = channel(r, "/uav/safety_distance");
  ASSERT_NE(g, nullptr);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(g->message_encoding, "cdr");
  EXPECT_NE(g->metadata.at("offered_qos_profiles").find("reliability: reliable"), std::string::npos);
  EXPECT_NE(s->metadata.at("offered_qos_profiles").find("durability: transient_local"), std::string::npos);
  std::size_t gestures = 0, rs = 0;
  for (const auto& m : r.messages) {
    if (m.channel_id == g->id) {
      ++gestures;
      const auto msg = decode<bilateral_msgs::msg::Gesture>(m.data);
      EXPECT_EQ(msg.gesture(), 1);
      EXPECT_EQ(msg.event_number(), 77u);
      EXPECT_EQ(msg.source(), "test");
    } else if (m.channel_id == s->id) {
      ++rs;
      EXPECT_DOUBLE_EQ(decode<bilateral_msgs::msg::SafetyDistance>(m.data).r_s(), 0.45);
    }
  }
  EXPECT_EQ(gestures, 500u) << "published 500 on a reliable keep-all topic";
  EXPECT_EQ(rs, 1u) << "the latched value, received on joining";
  bool schema_ok = false;
  for (const auto& sc : r.schemas) {
    if (sc.name == "bilateral_msgs/msg/Gesture") {
      schema_ok = sc.encoding == "ros2msg" && sc.data.find("MSG: std_msgs/Header") != std::string::npos;
    }
  }
  EXPECT_TRUE(schema_ok);
}

TEST(Recorder, KilledRecorderLeavesAFileReadableUpToItsLastChunk) {
  const std::string file = temp_path("killed.mcap");
  ChildProcess rec({RECORDER, "--out", file, "--topics", "/operator/gesture", "--chunk-size", "4"},
                   temp_path("rec2.log"));
  ChildProcess pub({BILATERAL_TOPIC, "pub", "/operator/gesture", "{gesture: 4, event_number: 5, source: kill_test}",
                    "--count", "300", "--rate", "300", "--wait-match", "5", "--keep-alive", "1"},
                   temp_path("gestures2.log"));
  ASSERT_EQ(pub.wait(30), 0) << pub.log();
  kill(rec.pid(), SIGKILL);
  rec.wait(5);
  const auto r = mcap::read_file(file);
  EXPECT_FALSE(r.complete) << "no summary after SIGKILL";
  EXPECT_GT(r.chunk_count, 3u);
  EXPECT_GT(r.messages.size(), 200u) << "all but the last, unfinished chunk";
  EXPECT_LE(r.messages.size(), 300u);
  for (const auto& m : r.messages) EXPECT_EQ(decode<bilateral_msgs::msg::Gesture>(m.data).source(), "kill_test");
}

TEST(Recorder, SplitsByDurationIntoCompleteFiles) {
  const std::string base = temp_path("split.mcap");
  ChildProcess rec({RECORDER, "--out", base, "--topics", "/operator/gesture", "--split-duration", "1"},
                   temp_path("rec3.log"));
  ChildProcess pub({BILATERAL_TOPIC, "pub", "/operator/gesture", "{gesture: 2, source: split}", "--count", "150",
                    "--rate", "50", "--wait-match", "5", "--keep-alive", "1"},
                   temp_path("gestures3.log"));
  ASSERT_EQ(pub.wait(30), 0) << pub.log();
  EXPECT_EQ(rec.stop(), 0);
  std::size_t total = 0, files = 0;
  for (int part = 0; part < 20; ++part) {
    const std::string f = part == 0 ? base : base.substr(0, base.size() - 5) + "_" + std::to_string(part) + ".mcap";
    const auto r = mcap::read_file(f);
    if (!r.error.empty() && r.error.rfind("cannot open", 0) == 0) break;
    EXPECT_TRUE(r.complete) << f << ": " << r.error;
    total += r.messages.size();
    ++files;
  }
  EXPECT_GE(files, 3u) << "3 s of samples in 1 s files";
  EXPECT_EQ(total, 150u) << "nothing lost across the splits";
}
