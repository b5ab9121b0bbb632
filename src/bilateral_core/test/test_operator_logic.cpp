// Parameter handler (fist + roll -> 12 r_s levels in [0.31, 0.62]), task manager and the
// haptic scheduler (one cue at once, then every 3 s while the warning holds, none once solved).
#include <gtest/gtest.h>

#include <cmath>

#include "bilateral_core/errors.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_core/simulated_operator.hpp"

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

// The simulated supervisor, its Myo inputs fed to the parameter handler as operator_sim's are:
// nothing before its reaction time, then a fist and one roll step (one level) per step
// interval until x_p moves on; r_s raised to the top once the UAV is through and clear.
namespace {
struct OperatorLoop {
  core::SimulatedOperator op;
  core::ParameterHandler ph{{}};
  int first_fist_step = -1;
  explicit OperatorLoop(core::SimulatedOperatorParams p) : op(p) {}
  // Steps of 10 ms from t0 to t1 with the UAV at x_c, x_p and d_obs as given.
  void run(double t0, double t1, const core::Vec2& x_c, const core::Vec2& x_p, double d_obs) {
    for (int k = 0; t0 + k * 0.01 < t1; ++k) {
      const double t = t0 + k * 0.01;
      const auto in = op.update(t, x_c, x_p, d_obs, ph.level());
      for (Pose g : in.gesture_events)
        if (g == Pose::Fist && first_fist_step < 0) first_fist_step = static_cast<int>(std::lround(t * 100));
      ph.on_myo(in.pose, in.roll);
    }
  }
};
}  // namespace

TEST(SimulatedOperator, AnswersAHelpCueAfterItsReactionTimeOneLevelPerStepUntilThePassageOpens) {
  core::SimulatedOperatorParams p;  // attentive: 1 s, 0.2 s per level
  OperatorLoop loop(p);
  const core::Vec2 at_door(2.5, 2.4), x_p(2.5, 2.4);
  loop.run(0.0, 0.5, at_door, x_p, 0.62);
  EXPECT_EQ(loop.ph.level(), 11) << "no cue, nothing";
  loop.op.on_help_cue(0.5);
  loop.run(0.5, 1.49, at_door, x_p, 0.62);
  EXPECT_EQ(loop.ph.level(), 11) << "nothing before the reaction time";
  EXPECT_LT(loop.first_fist_step, 0);
  loop.run(1.49, 3.6, at_door, x_p, 0.62);
  EXPECT_GE(loop.first_fist_step, 150) << "the fist after the reaction time and the arm's set-up";
  EXPECT_LE(loop.first_fist_step, 150 + static_cast<int>(p.arm_time * 100) + 2);
  // About (3.6 - 1.5 - arm_time) / 0.2 = 8 levels lowered, one per step interval.
  EXPECT_GE(loop.ph.level(), 11 - 9);
  EXPECT_LE(loop.ph.level(), 11 - 7);
  const int lowered_to = loop.ph.level();
  // x_p moves on 0.6 m (the passage opened): no further lowering.
  loop.run(3.6, 5.0, at_door, core::Vec2(2.5, 3.0), 0.4);
  EXPECT_LE(std::abs(loop.ph.level() - lowered_to), 1) << "it stops lowering once x_p moved on";
  EXPECT_FALSE(loop.ph.adjusting()) << "the fist released";
  EXPECT_EQ(loop.op.interventions(), 1);
  // Through the door and clear of the walls: raised back to the top level.
  loop.run(5.0, 9.0, core::Vec2(2.5, 4.2), core::Vec2(2.5, 4.8), 0.8);
  EXPECT_EQ(loop.ph.level(), 11);
  EXPECT_EQ(loop.op.interventions(), 2);
}

TEST(SimulatedOperator, TheSlowOperatorReactsLaterAndTheAbsentOneNever) {
  core::SimulatedOperatorParams slow;
  slow.reaction_time = 4.0;  // operator_sim.yaml reaction_time.slow
  OperatorLoop s(slow);
  s.op.on_help_cue(0.0);
  s.run(0.0, 3.99, {2.5, 2.4}, {2.5, 2.4}, 0.62);
  EXPECT_EQ(s.ph.level(), 11);
  s.run(3.99, 6.0, {2.5, 2.4}, {2.5, 2.4}, 0.62);
  EXPECT_GE(s.first_fist_step, 400);
  EXPECT_LT(s.ph.level(), 11);
  core::SimulatedOperatorParams absent;
  absent.reaction_time = -1;
  OperatorLoop a(absent);
  a.op.on_help_cue(0.0);
  a.run(0.0, 30.0, {2.5, 2.4}, {2.5, 2.4}, 0.62);
  EXPECT_EQ(a.ph.level(), 11);
  EXPECT_LT(a.first_fist_step, 0);
  EXPECT_EQ(a.op.interventions(), 0);
}
