// The fault log: every occurrence counted, the operator told at once and then at most once per
// interval while the fault goes on; kinds are independent.
#include <gtest/gtest.h>

#include "bilateral_protocols/device_faults.hpp"

namespace pr = bilateral::protocols;
using F = pr::DeviceFault;

TEST(DeviceFaultLog, TheFirstOccurrenceIsReportedThenAtMostOncePerInterval) {
  pr::DeviceFaultLog log(5.0);
  int reports = 0;
  for (int k = 0; k < 1000; ++k) reports += log.occurred(F::MalformedData, 0.01 * k) ? 1 : 0;  // 10 s
  EXPECT_EQ(reports, 2) << "at 0 s and 5 s";
  EXPECT_EQ(log.count(F::MalformedData), 1000u);
  EXPECT_TRUE(log.occurred(F::ItemAbsent, 9.99)) << "another kind has its own interval";
  EXPECT_TRUE(log.occurred(F::MalformedData, 10.0, 3));
  EXPECT_EQ(log.count(F::MalformedData), 1003u);
  EXPECT_EQ(log.json(),
            "{\"no_answer\":0,\"no_data\":0,\"item_absent\":1,\"wrong_up_axis\":0,\"malformed_data\":1003,"
            "\"device_emergency\":0,\"unsupported_version\":0,\"late_replies\":0,\"implausible_value\":0,"
            "\"command_unconfirmed\":0,\"failsafe_action\":0}");
}

// Every episode is announced: a fault that was cleared and comes back within the interval is a
// new episode and is reported at once (a consumer never sees lost -> back -> back); repeats
// within one episode stay thinned. Mutation checked: without the reset in cleared() (the
// previous log) the second loss at 2 s is not reported.
TEST(DeviceFaultLog, ANewEpisodeAfterAClearanceIsAlwaysAnnounced) {
  pr::DeviceFaultLog log(5.0);
  EXPECT_TRUE(log.occurred(F::NoData, 0.0));
  EXPECT_FALSE(log.occurred(F::NoData, 0.5)) << "a repeat within the episode";
  EXPECT_TRUE(log.cleared(F::NoData));
  EXPECT_FALSE(log.cleared(F::NoData)) << "no episode open: nothing to announce";
  EXPECT_TRUE(log.occurred(F::NoData, 2.0)) << "the second outage, 2 s after the first";
  EXPECT_TRUE(log.active(F::NoData));
  EXPECT_EQ(log.episodes(F::NoData), 2u);
  EXPECT_EQ(log.count(F::NoData), 3u);
}
