// Parameter handler (fist + roll -> 12 r_s levels in [0.31, 0.62]), task manager and the
// haptic scheduler (one cue at once, then every 3 s while the warning holds, none once solved).
#include <gtest/gtest.h>

#include "bilateral_core/errors.hpp"
#include "bilateral_core/operator_logic.hpp"

namespace core = bilateral::core;
using core::Pose;

TEST(ParameterHandler, TwelveLevelsBetweenRiAndRo) {
  core::ParameterHandler ph({});
  EXPECT_EQ(ph.level(), 11);
  EXPECT_DOUBLE_EQ(ph.r_s(), 0.62);
  EXPECT_DOUBLE_EQ(ph.r_s_of(0), 0.31);
  EXPECT_NEAR(ph.r_s_of(1), 0.31 + 0.31 / 11, 1e-12);
}

TEST(ParameterHandler, FistEnablesRollAdjustmentAndReleaseKeepsTheLevel) {
  core::ParameterHandler ph({});
  EXPECT_FALSE(ph.on_myo(Pose::Rest, 9));
  EXPECT_FALSE(ph.on_myo(Pose::Rest, 14));  // rolling without a fist does nothing
  EXPECT_EQ(ph.level(), 11);
  EXPECT_FALSE(ph.on_myo(Pose::Fist, 9));  // enable, anchored at roll 9
  EXPECT_TRUE(ph.adjusting());
  EXPECT_TRUE(ph.on_myo(Pose::Fist, 12));  // 3 steps -> 3 levels down
  EXPECT_EQ(ph.level(), 8);
  EXPECT_TRUE(ph.on_myo(Pose::Fist, 11));  // one back up
  EXPECT_EQ(ph.level(), 9);
  EXPECT_FALSE(ph.on_myo(Pose::Rest, 11));  // release
  EXPECT_FALSE(ph.adjusting());
  EXPECT_FALSE(ph.on_myo(Pose::Rest, 0));
  EXPECT_EQ(ph.level(), 9);
  ph.on_myo(Pose::Fist, 0);
  ph.on_myo(Pose::Fist, 18);  // clamps at level 0
  EXPECT_EQ(ph.level(), 0);
  EXPECT_DOUBLE_EQ(ph.r_s(), 0.31);
}

TEST(ParameterHandler, WaveGesturesStepOneLevel) {
  core::ParameterHandler ph({});
  EXPECT_TRUE(ph.on_myo(Pose::WaveIn, 9));
  EXPECT_EQ(ph.level(), 10);
  EXPECT_FALSE(ph.on_myo(Pose::WaveIn, 9)) << "held: no repeat";
  ph.on_myo(Pose::Rest, 9);
  ph.on_myo(Pose::WaveIn, 9);
  EXPECT_EQ(ph.level(), 9);
  ph.on_myo(Pose::WaveOut, 9);
  EXPECT_EQ(ph.level(), 10);
  ph.on_myo(Pose::Rest, 9);
  ph.on_myo(Pose::WaveOut, 9);
  EXPECT_EQ(ph.level(), 11);
  EXPECT_FALSE(ph.on_myo(Pose::Rest, 9));
  EXPECT_FALSE(ph.on_myo(Pose::WaveOut, 9)) << "already at the top";
}

TEST(ParameterHandler, InvalidParametersAreRejectedByName) {
  core::ParameterHandlerParams p;
  p.levels = 1;
  try {
    core::ParameterHandler ph(p);
    FAIL();
  } catch (const core::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "levels");
  }
}

TEST(TaskManager, FingersSpreadSelectsTheFreshHandPosition) {
  core::TaskManager tm({});
  EXPECT_FALSE(tm.on_gesture(Pose::FingersSpread, 0.0).has_value()) << "no hand yet";
  tm.on_hand(core::Vec2(1, 2), 1.0);
  EXPECT_FALSE(tm.on_gesture(Pose::Fist, 1.1).has_value());
  const auto t = tm.on_gesture(Pose::FingersSpread, 1.2);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(*t, core::Vec2(1, 2));
  EXPECT_FALSE(tm.on_gesture(Pose::FingersSpread, 2.0).has_value()) << "hand position 1 s old";
  EXPECT_EQ(*tm.on_click(core::Vec2(3, 4), 2.0), core::Vec2(3, 4));
}

TEST(HapticScheduler, OneCueEveryPeriodWhileActiveNoneOnceSolved) {
  core::HapticScheduler hs({});
  int cues = 0;
  std::vector<double> times;
  hs.on_warning(1, true, 5.0);
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    const double t = 5.0 + k * 0.01;
    if (k % 50 == 0) hs.on_warning(1, true, t);  // the selector repeats its request
    for (const auto& c : hs.tick(t)) {
      ++cues;
      times.push_back(c.t);
      EXPECT_EQ(c.pattern, 2) << "help requests feel like the travelling wave";
    }
  }
  EXPECT_EQ(cues, 4);  // t = 5, 8, 11, 14
  EXPECT_NEAR(times[1] - times[0], 3.0, 0.011);
  hs.on_warning(1, false, 15.1);
  EXPECT_TRUE(hs.tick(20.0).empty());
  EXPECT_FALSE(hs.any_active());
}
