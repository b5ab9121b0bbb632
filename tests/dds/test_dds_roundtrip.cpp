// Two processes exchange every message type of idl/ and the values come back exactly.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "bilateral_dds/pubsub.hpp"
#include "child_process.hpp"
#include "bilateral_msgs/testing/fill.hpp"

namespace bd = bilateral::dds;
using namespace std::chrono_literals;

namespace {
template <class T>
void expect_round_trip(bd::Node& node, int seed) {
  std::string name = bilateral_msgs_reflection::Reflect<T>::ros_name;
  const std::string short_name = name.substr(name.rfind('/') + 1);
  std::mutex m;
  std::condition_variable cv;
  std::vector<T> got;
  bd::Subscriber<T> sub(node, "/test/" + short_name + "/echo", bd::QosClass::Event, [&](const T& msg) {
    std::lock_guard<std::mutex> lock(m);
    got.push_back(msg);
    cv.notify_all();
  });
  bd::Publisher<T> pub(node, "/test/" + short_name, bd::QosClass::Event);
  // Wait for both directions to match before publishing (bounded).
  const auto end = std::chrono::steady_clock::now() + 10s;
  while ((pub.counters().matched == 0 || sub.counters().matched == 0) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_GT(pub.counters().matched.load(), 0u) << short_name << ": echo peer never matched";
  ASSERT_GT(sub.counters().matched.load(), 0u) << short_name << ": echo writer never matched";
  // Matching is per direction: the peer's echo writer may not know our reader yet. Ping with
  // a warm-up sample until one comes back (bounded), then test on a clean slate.
  const T warmup = bilateral::test::filled<T>(seed + 500);
  bool echoed = false;
  std::size_t sent = 0;
  for (int i = 0; i < 100 && !echoed; ++i) {
    pub.publish(warmup);
    ++sent;
    std::unique_lock<std::mutex> lock(m);
    echoed = cv.wait_for(lock, 50ms, [&] { return !got.empty(); });
  }
  ASSERT_TRUE(echoed) << short_name << ": no echo within 5 s";
  {
    // The warm-ups sent before the echo writer knew us are lost; those after it may still be in
    // flight: wait until no more arrives for a moment (bounded), then start clean.
    std::unique_lock<std::mutex> lock(m);
    std::size_t seen = got.size();
    while (seen < sent && cv.wait_for(lock, 100ms, [&] { return got.size() > seen; })) seen = got.size();
    got.clear();
  }
  const T a = bilateral::test::filled<T>(seed);
  const T b = bilateral::test::filled<T>(seed + 37);
  ASSERT_FALSE(a == b);
  ASSERT_TRUE(pub.publish(a));
  ASSERT_TRUE(pub.publish(b));
  std::unique_lock<std::mutex> lock(m);
  cv.wait_for(lock, 5s, [&] { return got.size() >= 2; });
  ASSERT_EQ(got.size(), 2u) << short_name;
  EXPECT_TRUE(got[0] == a) << short_name << ": first sample differs after the round trip";
  EXPECT_TRUE(got[1] == b) << short_name << ": second sample differs after the round trip";
}
}  // namespace

TEST(DdsRoundTrip, EveryMessageTypeRoundTripsExactlyThroughAnotherProcess) {
  bilateral::test::ChildProcess peer({DDS_ECHO_PEER}, bilateral::test::temp_path("echo_peer.log"));
  bd::NodeOptions opts;
  opts.name = "test_dds_roundtrip";
  bd::Node node(opts);
  int types = 0;
  bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
    using T = typename decltype(tag)::type;
    expect_round_trip<T>(node, 7 * ++types);
  });
  EXPECT_EQ(types, 50) << "every IDL struct is exercised (the contract and ROS 2 standard types, and the ROS 2 graph "
                          "and parameter-service types)";
  EXPECT_TRUE(peer.running()) << peer.log();
  EXPECT_EQ(peer.stop(), 0) << "peer must exit cleanly on SIGTERM\n" << peer.log();
}
