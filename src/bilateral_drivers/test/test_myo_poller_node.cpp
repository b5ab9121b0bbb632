// MyoPollerNode without a socket, DDS or a clock: the poll cycle's decisions (which reply is
// published, what is counted and reported, when the streamer is lost and back, which pose changes
// become gesture events). Replies are the streamer's text as the thesis's appendix D gives it
// ("<pose> ; <arm> ; <lock> ; <roll> ; <pitch> ; <yaw>", NUL-padded to 100 bytes), written here
// by hand, not by an encoder of the project.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bilateral_drivers/myo_poller_node.hpp"
#include "fault_recorder.hpp"
#include "lossy_link.hpp"

namespace drv = bilateral::drivers;
namespace GC = bilateral_msgs::msg::Gesture_Constants;
using bilateral::protocols::DeviceFault;

namespace {

std::vector<uint8_t> reply(const std::string& text) {
  std::vector<uint8_t> d(100, 0);
  std::copy(text.begin(), text.end(), d.begin());
  return d;
}

struct Harness {
  std::vector<bilateral_msgs::msg::MyoState> states;
  std::vector<bilateral_msgs::msg::Gesture> gestures;
  drv::test::FaultRecorder faults;  // before the node, which reports to it
  std::vector<std::string> order;   // "state" / "gesture", in publication order
  drv::MyoPollerNode node;

  explicit Harness(double timeout_s = 1.0)
      : node({10, timeout_s},
             {[this](const bilateral_msgs::msg::MyoState& m) {
                states.push_back(m);
                order.push_back("state");
              },
              [this](const bilateral_msgs::msg::Gesture& g) {
                gestures.push_back(g);
                order.push_back("gesture");
              },
              faults.outputs()},
             bilateral::nodes::stamp_from_seconds, "10.0.0.5:5000", 0.0) {}

  /// One poll cycle: `waiting` found before the request, `replies` within its window.
  void cycle(double t, const std::vector<std::string>& replies, const std::vector<std::string>& waiting = {}) {
    for (const auto& w : waiting) {
      const auto d = reply(w);
      node.on_waiting_reply(d.data(), d.size(), t);
    }
    if (replies.empty()) node.on_window_timeout();
    for (const auto& r : replies) {
      const auto d = reply(r);
      node.on_reply(d.data(), d.size(), t);
    }
    node.end_cycle(t);
  }
};

}  // namespace

TEST(MyoPollerNode, PublishesTheReplyWithEveryFieldAndTheCycleTimeAsStamp) {
  Harness h;
  h.cycle(0.1, {"fist ; Right Arm ; Unlocked ; 9 ; 10 ; 11"});
  ASSERT_EQ(h.states.size(), 1u);
  const auto& m = h.states[0];
  EXPECT_EQ(m.pose(), GC::FIST);
  EXPECT_EQ(m.arm(), 1);  // MyoState ARM_RIGHT
  EXPECT_TRUE(m.unlocked());
  EXPECT_TRUE(m.on_arm());
  EXPECT_EQ(m.roll(), 9);
  EXPECT_EQ(m.pitch(), 10);
  EXPECT_EQ(m.yaw(), 11);
  EXPECT_EQ(m.header().stamp().sec(), 0);
  EXPECT_NEAR(m.header().stamp().nanosec(), 100000000u, 1000u);
  EXPECT_EQ(h.node.counters().replies, 1u);
  EXPECT_TRUE(h.gestures.empty()) << "the first pose is no change";
}

TEST(MyoPollerNode, OfSeveralRepliesInOneWindowTheNewestIsPublishedAndTheOthersCounted) {
  Harness h;
  h.cycle(0.1, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1", "fist ; Right Arm ; Locked ; 2 ; 2 ; 2",
                "waveIn ; Right Arm ; Locked ; 3 ; 3 ; 3"});
  ASSERT_EQ(h.states.size(), 1u) << "one state per cycle, not one per reply";
  EXPECT_EQ(h.states[0].pose(), GC::WAVE_IN);
  EXPECT_EQ(h.states[0].roll(), 3);
  EXPECT_EQ(h.node.counters().superseded, 2u);
}

// Replies waiting before a request while every earlier request was answered are strays
// (duplicates, another client's): counted, reported, never published.
TEST(MyoPollerNode, StrayRepliesWaitingWhileNoRequestIsUnansweredAreCountedReportedNotPublished) {
  Harness h;
  const std::string wave = "waveOut ; Right Arm ; Locked ; 1 ; 1 ; 1";
  h.cycle(0.1, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"}, {wave, wave, wave});
  EXPECT_EQ(h.node.counters().stray, 3u);
  EXPECT_EQ(h.node.counters().late, 0u);
  ASSERT_EQ(h.faults.count(DeviceFault::LateReplies), 3u);
  ASSERT_EQ(h.states.size(), 1u) << "this cycle's own reply is published";
  EXPECT_EQ(h.states[0].pose(), 0) << "rest, not the stray waveOut";
  h.cycle(0.2, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"});
  EXPECT_EQ(h.faults.count(DeviceFault::LateReplies), 3u) << "no report for a cycle without strays";
}

// A streamer slower than the window (70 ms at 10 Hz: every reply after its 50 ms window) is
// published one period late, every cycle, and never lost. Mutation checked: discarding the
// waiting reply (the previous behaviour) publishes nothing and reports the streamer lost.
TEST(MyoPollerNode, AStreamerSlowerThanTheWindowIsPublishedOnePeriodLateAndNeverLost) {
  Harness h;
  h.cycle(0.1, {});  // the first request's reply misses its window
  for (int k = 2; k <= 30; ++k) h.cycle(0.1 * k, {}, {"fist ; Right Arm ; Locked ; 1 ; 1 ; " + std::to_string(k % 18)});
  EXPECT_EQ(h.states.size(), 29u);
  EXPECT_EQ(h.node.counters().late, 29u);
  EXPECT_EQ(h.node.counters().stray, 0u);
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u) << "a slow streamer is not a lost one";
  // A reply within the window again supersedes a late one of the same cycle.
  h.cycle(3.1, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"});
  h.cycle(3.2, {}, {});
  h.cycle(3.3, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"}, {"fist ; Right Arm ; Locked ; 1 ; 1 ; 1"});
  EXPECT_EQ(h.states.back().pose(), 0) << "this window's reply is fresher than the late one";
}

// Datagrams from another sender are counted and reported, never parsed as replies.
TEST(MyoPollerNode, DatagramsFromOtherSendersAreCountedAndReported) {
  Harness h;
  h.node.on_foreign_datagram(0.05);
  h.node.on_foreign_datagram(0.06);
  h.cycle(0.1, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"});
  EXPECT_EQ(h.node.counters().other_senders, 2u);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 2u);
  EXPECT_EQ(h.states.size(), 1u);
}

TEST(MyoPollerNode, MalformedRepliesAreCountedReportedAndDoNotHideAValidOne) {
  Harness h;
  // Appendix D's fields are six, separated by " ; "; angles are 0..18.
  h.cycle(0.1, {"fist ; Right Arm ; Locked ; 1 ; 1", "fist ; Right Arm ; Locked ; 1 ; 1 ; 19",
                "dance ; Right Arm ; Locked ; 1 ; 1 ; 1", "rest ; Left Arm ; Locked ; 4 ; 5 ; 6"});
  EXPECT_EQ(h.node.counters().malformed, 3u);
  EXPECT_EQ(h.faults.count(DeviceFault::MalformedData), 3u);
  ASSERT_EQ(h.states.size(), 1u);
  EXPECT_EQ(h.states[0].arm(), 2);  // ARM_LEFT
  EXPECT_EQ(h.node.counters().superseded, 0u) << "a malformed reply is not a valid one superseded";

  const std::vector<uint8_t> short_reply(99, 'x');
  h.node.on_reply(short_reply.data(), short_reply.size(), 0.2);
  h.node.end_cycle(0.2);
  EXPECT_EQ(h.node.counters().malformed, 4u);
  EXPECT_EQ(h.states.size(), 1u);
}

TEST(MyoPollerNode, APoseChangeIsOneGestureEventPublishedBeforeTheStateThatCarriesIt) {
  Harness h;
  h.cycle(0.1, {"rest ; Right Arm ; Unlocked ; 9 ; 9 ; 9"});
  h.cycle(0.2, {"rest ; Right Arm ; Unlocked ; 9 ; 9 ; 9"});
  h.cycle(0.3, {"fingersSpread ; Right Arm ; Unlocked ; 9 ; 9 ; 9"});
  h.cycle(0.4, {"fingersSpread ; Right Arm ; Unlocked ; 9 ; 9 ; 9"});
  h.cycle(0.5, {"rest ; Right Arm ; Unlocked ; 9 ; 9 ; 9"});
  ASSERT_EQ(h.gestures.size(), 2u);
  EXPECT_EQ(h.gestures[0].gesture(), GC::FINGERS_SPREAD);
  EXPECT_EQ(h.gestures[0].previous(), GC::REST);
  EXPECT_EQ(h.gestures[0].event_number(), 1u);
  EXPECT_EQ(h.gestures[0].source(), "myo");
  EXPECT_EQ(h.gestures[1].gesture(), GC::REST);
  EXPECT_EQ(h.gestures[1].event_number(), 2u);
  const std::vector<std::string> expected = {"state", "state", "gesture", "state", "state", "gesture", "state"};
  EXPECT_EQ(h.order, expected);
}

TEST(MyoPollerNode, NotOnArmIsPublishedAsSuchAndUnknownOnTheArmIsNot) {
  Harness h;
  h.cycle(0.1, {"Not on arm ; None ; Locked ; 0 ; 0 ; 0"});
  h.cycle(0.2, {"unknown ; Right Arm ; Locked ; 0 ; 0 ; 0"});
  ASSERT_EQ(h.states.size(), 2u);
  EXPECT_FALSE(h.states[0].on_arm());
  EXPECT_EQ(h.states[0].pose(), GC::UNKNOWN);
  EXPECT_TRUE(h.states[1].on_arm());
  EXPECT_EQ(h.states[1].pose(), GC::UNKNOWN);
}

TEST(MyoPollerNode, ASilentStreamerIsLostOnceAfterTheTimeoutAndClearedWhenItAnswers) {
  Harness h(1.0);
  // It never answered: lost 1 s after start, not before, and only once.
  for (int k = 1; k <= 9; ++k) h.cycle(0.1 * k, {});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
  for (int k = 10; k <= 25; ++k) h.cycle(0.1 * k + 0.001, {});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  EXPECT_EQ(h.node.counters().timeouts, 25u);
  // It answers: cleared once, published.
  h.cycle(2.6, {"rest ; Right Arm ; Locked ; 1 ; 1 ; 1"});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
  EXPECT_EQ(h.states.size(), 1u);
  // Silent again after a reply: lost again only after the timeout from that reply.
  h.cycle(3.5, {});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
  h.cycle(3.7, {});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 2u);
}

TEST(MyoPollerNode, OnlyMalformedRepliesKeepTheStreamerLost) {
  Harness h(1.0);
  for (int k = 1; k <= 15; ++k) h.cycle(0.1 * k, {"garbage"});
  EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u) << "a streamer that answers nothing valid is silent";
  EXPECT_EQ(h.node.counters().malformed, 15u);
  EXPECT_TRUE(h.states.empty());
}

TEST(MyoPollerNode, TheWindowIsHalfThePeriodAndBadRatesAreRefused) {
  Harness h;
  EXPECT_EQ(h.node.window_ms(), 50);
  EXPECT_DOUBLE_EQ(h.node.period(), 0.1);
  const drv::MyoPollerNode::Outputs none{};
  EXPECT_THROW(drv::MyoPollerNode({0, 1}, none, bilateral::nodes::stamp_from_seconds, "x", 0), std::invalid_argument);
  EXPECT_THROW(drv::MyoPollerNode({101, 1}, none, bilateral::nodes::stamp_from_seconds, "x", 0), std::invalid_argument);
  EXPECT_THROW(drv::MyoPollerNode({10, 0}, none, bilateral::nodes::stamp_from_seconds, "x", 0), std::invalid_argument);
}

TEST(MyoPollerNode, ExitStatisticsCarryEveryCounter) {
  Harness h;
  const std::string rest = "rest ; Right Arm ; Locked ; 1 ; 1 ; 1";
  h.cycle(0.1, {rest, rest, "bad"}, {rest, rest});
  h.cycle(0.2, {});
  h.cycle(0.3, {}, {rest});
  h.node.on_foreign_datagram(0.35);
  EXPECT_EQ(h.node.stats_json(),
            "{\"replies\":2,\"malformed\":1,\"timeouts\":2,\"late\":1,\"superseded\":1,\"stray\":2,"
            "\"other_senders\":1}");
}

// The link between the Myo streamer and the driver, the replies impaired one way at a time
// (lossy_link.hpp): 40 poll cycles at 10 Hz, the streamer answering each request after 10 ms.
// What each impairment must do:
TEST(MyoPollerNode, OverALossyLinkEachImpairmentHasItsDocumentedEffect) {
  using namespace drv::test;
  for (Impairment imp : every_impairment()) {
    SCOPED_TRACE(name(imp));
    Harness h;
    std::vector<Datagram> sent;
    for (int k = 0; k < 40; ++k) sent.push_back({0.1 * (k + 1) + 0.01, reply("rest ; Right Arm ; Locked ; 1 ; 1 ; 1")});
    const auto got = through_link(sent, imp);
    std::size_t next = 0;
    double back_at = -1;
    for (int k = 0; k < 40; ++k) {
      const double t = 0.1 * (k + 1), window_end = t + 0.05;
      for (; next < got.size() && got[next].t < t; ++next) h.node.on_waiting_reply(got[next].bytes.data(), 100, t);
      bool any = false;
      for (; next < got.size() && got[next].t <= window_end; ++next, any = true)
        h.node.on_reply(got[next].bytes.data(), 100, got[next].t);
      if (!any) h.node.on_window_timeout();
      const std::size_t before = h.states.size();
      h.node.end_cycle(window_end);
      if (back_at < 0 && t > 2.5 && h.states.size() > before) back_at = t;
    }
    const auto& c = h.node.counters();
    switch (imp) {
      case Impairment::DropOne:
        EXPECT_EQ(h.states.size(), 39u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
        break;
      case Impairment::DropEvery:
        EXPECT_EQ(h.states.size(), 36u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
        break;
      case Impairment::Delay:  // every reply 60 ms after its request: after its 50 ms window
        EXPECT_EQ(h.states.size(), 39u) << "each published one period late";
        EXPECT_EQ(c.late, 39u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u) << "a slow streamer is not a lost one";
        break;
      case Impairment::Duplicate:
        EXPECT_EQ(h.states.size(), 40u) << "one state per cycle";
        EXPECT_EQ(c.superseded, 4u);
        break;
      case Impairment::Reorder:
        EXPECT_EQ(h.states.size(), 37u) << "the 3 overtaken cycles have no reply of their own";
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 0u);
        break;
      case Impairment::Silence:
        EXPECT_EQ(h.faults.count(DeviceFault::NoData), 1u);
        EXPECT_EQ(h.faults.count(DeviceFault::NoData, /*cleared=*/true), 1u);
        EXPECT_GT(back_at, 0);
        EXPECT_LE(back_at, 2.6 + 1e-9) << "back at the first cycle after the link's return";
        break;
    }
  }
}
