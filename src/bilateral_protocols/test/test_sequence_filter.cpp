// The out-of-order filter the OptiTrack, XSens and AR.Drone drivers share.
#include <gtest/gtest.h>

#include "bilateral_protocols/sequence_filter.hpp"

using bilateral::protocols::SequenceFilter;
using V = SequenceFilter::Verdict;

TEST(SequenceFilter, DropsDuplicatesAndLateDatagramsAndAcceptsGaps) {
  SequenceFilter f(1000);
  EXPECT_EQ(f.check(10), V::Fresh);
  EXPECT_EQ(f.check(11), V::Fresh);
  EXPECT_EQ(f.check(11), V::Stale) << "duplicate";
  EXPECT_EQ(f.check(15), V::Fresh) << "a gap is not an error here (the drivers count gaps)";
  EXPECT_EQ(f.check(13), V::Stale) << "arrived after 15";
  EXPECT_EQ(f.check(16), V::Fresh);
  EXPECT_EQ(f.stale(), 2u);
  EXPECT_EQ(f.last(), 16);
}

TEST(SequenceFilter, ABigStepBackIsARestartOfTheSource) {
  SequenceFilter f(1000);
  f.check(50000);
  EXPECT_EQ(f.check(49001), V::Stale) << "999 back: late";
  EXPECT_EQ(f.check(1), V::Restarted) << "49999 back: the source counts from 0 again";
  EXPECT_EQ(f.check(2), V::Fresh);
  EXPECT_EQ(f.restarts(), 1u);
  EXPECT_EQ(f.stale(), 1u);
}

TEST(SequenceFilter, AfterForgetTheNextNumberIsAcceptedWhateverItIs) {
  SequenceFilter f(1000);
  f.check(700);
  EXPECT_EQ(f.check(5), V::Stale) << "within the window: late";
  f.forget();  // the device was silent
  EXPECT_EQ(f.check(5), V::Fresh);
  EXPECT_EQ(f.check(4), V::Stale);
}

// A source restarted after a short pause (MVN Studio's stream stopped for 0.4 s and started
// again) counts up from below the last number, well inside the restart window: three rising
// stale numbers in a row are a new stream, accepted at the third (mutation: without the run
// rule the first 1000 samples of the new stream, 16.7 s at 60 Hz, are dropped).
TEST(SequenceFilter, ARisingRunBelowTheLastNumberIsARestartInsideTheWindow) {
  SequenceFilter f(1000, 3);
  for (int k = 0; k <= 600; ++k) f.check(k);
  EXPECT_EQ(f.check(0), V::Stale);
  EXPECT_EQ(f.check(1), V::Stale);
  EXPECT_EQ(f.check(2), V::Restarted);
  EXPECT_EQ(f.check(3), V::Fresh);
  EXPECT_EQ(f.restarts(), 1u);
  EXPECT_EQ(f.stale(), 2u);
}

// Reordering and duplication never make a rising run of three: swapped pairs, repeated
// datagrams and one late datagram among fresh ones are dropped, nothing is taken for a restart.
TEST(SequenceFilter, ReorderedAndDuplicatedDatagramsAreNotARestart) {
  SequenceFilter f(1000, 3);
  const int order[] = {2, 1, 4, 3, 6, 5, 6, 6, 7, 7, 9, 8, 10, 8, 11};
  int stale = 0;
  for (int n : order) stale += f.check(n) == V::Stale ? 1 : 0;
  EXPECT_EQ(stale, 8);
  EXPECT_EQ(f.restarts(), 0u);
  EXPECT_EQ(f.last(), 11);
}
