// The stream watchdog: fresh within the timeout, one Lost edge per loss, one Back edge when
// samples return; a stream that never starts is lost only when armed.
#include <gtest/gtest.h>

#include "bilateral_core/errors.hpp"
#include "bilateral_core/stream_watchdog.hpp"

using bilateral::core::StreamWatchdog;
using Edge = StreamWatchdog::Edge;

TEST(StreamWatchdog, OneLostEdgePerLossAndOneBackEdge) {
  StreamWatchdog w(0.2);
  EXPECT_EQ(w.check(10.0), Edge::None) << "no sample yet, not armed: nothing to lose";
  EXPECT_FALSE(w.fresh(10.0));
  EXPECT_EQ(w.feed(10.0), Edge::None);
  EXPECT_TRUE(w.fresh(10.2));
  EXPECT_EQ(w.check(10.2), Edge::None) << "exactly the timeout is still fresh";
  EXPECT_EQ(w.check(10.21), Edge::Lost);
  EXPECT_EQ(w.check(11.0), Edge::None) << "lost once, not on every check";
  EXPECT_TRUE(w.lost());
  EXPECT_EQ(w.feed(11.5), Edge::Back);
  EXPECT_EQ(w.feed(11.6), Edge::None);
  EXPECT_EQ(w.check(11.9), Edge::Lost) << "a second loss is a second edge";
}

TEST(StreamWatchdog, AnArmedWatchdogReportsAStreamThatNeverStarts) {
  StreamWatchdog w(1.0, 5.0);
  EXPECT_EQ(w.check(5.9), Edge::None);
  EXPECT_EQ(w.check(6.01), Edge::Lost);
  EXPECT_EQ(w.feed(7.0), Edge::Back);
  EXPECT_THROW(StreamWatchdog(0.0), bilateral::core::ParameterError);
}
