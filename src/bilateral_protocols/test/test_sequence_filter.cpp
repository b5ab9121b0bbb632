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
