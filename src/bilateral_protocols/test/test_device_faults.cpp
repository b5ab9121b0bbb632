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
            "\"device_emergency\":0,\"unsupported_version\":0,\"late_replies\":0}");
}
