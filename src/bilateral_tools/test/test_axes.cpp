// Nice axis ticks: steps of 1, 2, 2.5 or 5 x 10^k covering the data, labels without noise.
#include <gtest/gtest.h>

#include <cmath>

#include "bilateral_plots/axes.hpp"

using bilateral::plots::nice_ticks;

TEST(NiceTicks, RoundStepsCoverTheData) {
  // The old figures divided [0.91, 2.53] into four equal parts: 0.91, 1.32, 1.72, ...
  const auto t = nice_ticks(0.91, 2.53, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_DOUBLE_EQ(t.lo, 0.5);
  EXPECT_DOUBLE_EQ(t.hi, 3.0);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_EQ(t.label(t.values[1]), "1.0");
  const auto d = nice_ticks(0.26, 1.96, 4);  // d_obs and r_s, metres
  EXPECT_DOUBLE_EQ(d.step, 0.5);
  const auto q = nice_ticks(0.0, 14.2, 8);  // a door run, seconds
  EXPECT_DOUBLE_EQ(q.step, 2.0);
  EXPECT_DOUBLE_EQ(q.hi, 16.0);
  EXPECT_EQ(q.label(4.0), "4");
  const auto quarter = nice_ticks(0.0, 1.0, 4);
  EXPECT_DOUBLE_EQ(quarter.step, 0.25);
  EXPECT_EQ(quarter.label(0.25), "0.25");
  const auto flat = nice_ticks(1.0, 1.0, 4);  // a constant series
  EXPECT_LE(flat.lo, 0.5);
  EXPECT_GE(flat.hi, 1.5);
}

TEST(NiceTicks, EveryStepIsOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  for (double span : {0.013, 0.7, 3.3, 47.0, 1234.0}) {
    for (int n : {3, 5, 8}) {
      const auto t = nice_ticks(-span / 3, span, n);
      const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-9));
      EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
                  std::abs(mantissa - 5) < 1e-9)
          << span << " " << n << ": " << t.step;
      EXPECT_LE(static_cast<int>(t.values.size()) - 1, n + 1);
      EXPECT_LE(t.lo, -span / 3 + 1e-12);
      EXPECT_GE(t.hi, span - 1e-12);
    }
  }
}
