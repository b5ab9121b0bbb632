// The referee and the target analysis without DDS: verdicts measured from state samples
// against the map (contact, reach, redefinition, blocking, timeout) and the expectations the
// map implies (unreachable -> redefined, absent operator where help is needed -> blocked).
#include <gtest/gtest.h>

#include "bilateral_app/run_summary.hpp"
#include "bilateral_app/target_analysis.hpp"
#include "bilateral_app/trial_referee.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;
using core::Vec2;

namespace {
app::Scenario room(double gap_half_width) {
  app::Scenario sc;
  sc.map = core::ObstacleMap::from_segments(
      {{{0.0, 3.0}, {2.5 - gap_half_width, 3.0}}, {{2.5 + gap_half_width, 3.0}, {5.0, 3.0}}},
      core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
  sc.start = {2.5, 1.2, 1};
  sc.targets = {{2.5, 4.8}};
  return sc;
}
struct Room {
  app::Scenario sc;
  app::TargetAnalyser analyser;
  app::TrialReferee ref;
  explicit Room(double gap, app::RefereeParams p = {}) : sc(room(gap)), analyser(sc), ref(sc, p) {}
  void begin(const Vec2& start, const Vec2& target, bool absent = false) {
    const auto a = analyser.analyse(start, target);
    ref.begin(0.0, start, target, a, analyser.derived_outcome(a, absent));
  }
};
}  // namespace

TEST(TargetAnalysis, TheThesisDoorIsPassableButNeedsHelpANarrowGapIsAWall) {
  Room door(0.35), gap(0.25);
  const auto d = door.analyser.analyse({2.5, 1.2}, {2.5, 4.8});
  EXPECT_TRUE(d.reachable) << "0.7 m door: 0.35 m > hard clearance 0.31 m";
  EXPECT_TRUE(d.needs_help) << "0.35 m < r_o = 0.62 m";
  EXPECT_EQ(door.analyser.derived_outcome(d, false), app::Outcome::Reached);
  EXPECT_EQ(door.analyser.derived_outcome(d, true), app::Outcome::Blocked);
  const auto g = gap.analyser.analyse({2.5, 1.2}, {2.5, 4.8});
  EXPECT_FALSE(g.reachable) << "0.50 m gap: narrower than 2 x 0.31 m";
  EXPECT_LT(g.goal.y(), 3.0) << "the redefined target stays on the start's side";
  EXPECT_GE(gap.sc.map.d_obs(g.goal), gap.sc.hold_clearance - 1e-9) << "a point the UAV can hold";
  EXPECT_NEAR(g.goal.x(), 2.5, 0.051) << "the closest such point to the target: in front of the gap";
  EXPECT_EQ(gap.analyser.derived_outcome(g, false), app::Outcome::Redefined);
  EXPECT_EQ(gap.analyser.derived_outcome(g, true), app::Outcome::Redefined) << "holding it needs no help";
  const auto open = door.analyser.analyse({1.0, 1.2}, {4.0, 1.5});
  EXPECT_TRUE(open.reachable);
  EXPECT_FALSE(open.needs_help);
}

TEST(TrialReferee, AContactIsACollisionWhateverTheComponentsClaim) {
  Room r(0.35);
  r.begin({1.0, 1.2}, {1.0, 2.5});
  r.ref.on_state(0.1, {1.0, 2.0}, 1.0);
  EXPECT_TRUE(r.ref.active());
  r.ref.on_state(0.2, {1.0, 3.0 - 0.26}, 1.0);  // the disc touches the wall y = 3
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Collided);
  EXPECT_FALSE(r.ref.verdict().crash_reported) << "measured from the state alone";
  r.ref.on_state(0.3, {1.0, 2.5}, 0.0);  // at the target after the crash: still a collision
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Collided);
}

TEST(TrialReferee, AContactBeforeTheFirstTargetCountsForTheFirstTrial) {
  Room r(0.35);
  r.ref.on_state(0.0, {1.0, 2.8}, 0.0);  // 0.20 m from the wall: touching before any target
  r.ref.on_state(0.1, {1.0, 2.0}, 0.0);
  r.begin({1.0, 2.0}, {1.0, 1.0});
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Collided);
  EXPECT_NEAR(r.ref.verdict().min_clearance, 0.2, 1e-9);
}

TEST(TrialReferee, TheSimulatorsCrashReportEndsTheTrialAsCollided) {
  Room r(0.35);
  r.begin({1.0, 1.2}, {1.0, 2.5});
  r.ref.on_collision_report(0.5, {1.0, 2.74}, 1.3);
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Collided);
  EXPECT_DOUBLE_EQ(r.ref.verdict().impact_speed, 1.3);
}

TEST(TrialReferee, ReachedOnlyWithinTheToleranceOfTheOriginalTarget) {
  Room r(0.35);
  r.begin({1.0, 1.2}, {1.0, 2.0});
  r.ref.on_state(1.0, {1.0, 1.80}, 0.3);
  EXPECT_TRUE(r.ref.active()) << "0.20 m away";
  r.ref.on_state(1.1, {1.0, 1.86}, 0.3);
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Reached);
  EXPECT_TRUE(r.ref.verdict().as_expected());
  EXPECT_DOUBLE_EQ(r.ref.verdict().time_to_goal(), 1.1);
}

TEST(TrialReferee, RedefinedNeedsAnUnreachableTargetAndRestAtTheRedefinedOne) {
  Room r(0.25);
  r.begin({2.5, 1.2}, {2.5, 4.8});
  const Vec2 goal = r.ref.verdict().goal;
  r.ref.on_state(5.0, goal, 0.5);
  EXPECT_TRUE(r.ref.active()) << "passing through is not arriving";
  r.ref.on_state(5.5, goal + Vec2(0.05, 0), 0.05);
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Redefined);
  EXPECT_TRUE(r.ref.verdict().as_expected());
  // The same place with a reachable target is not an arrival.
  Room d(0.35);
  d.begin({2.5, 1.2}, {2.5, 4.8});
  d.ref.on_state(5.5, goal, 0.0);
  EXPECT_TRUE(d.ref.active());
}

// Blocked is measured: no progress towards the goal for the last 2 s of the trial in front of
// a passage that exists at r_i but not at r_o; hover drift of +-0.15 m is no progress, and the
// help requests are counted beside the verdict, not part of it.
TEST(TrialReferee, BlockedIsNoProgressInFrontOfAPassageThatNeedsHelp) {
  app::RefereeParams p;
  p.timeout = 10;
  Room r(0.35, p);
  r.begin({2.5, 1.2}, {2.5, 4.8}, true);
  EXPECT_EQ(r.ref.verdict().expected, app::Outcome::Blocked) << "absent operator, the door needs help";
  for (int k = 0; k <= 500; ++k) {
    const double t = k * 0.02;
    const Vec2 drift(0.15 * std::sin(t * 1.7), 0.15 * std::sin(t * 1.1 + 2));
    r.ref.on_state(t, Vec2(2.5, t < 4 ? 1.2 + 0.2 * t : 2.0) + (t < 4 ? Vec2(0, 0) : drift), 0.2);
    if (k == 300) r.ref.on_help(t, true);
    if (k == 350) r.ref.on_help(t, false);  // withdrawn or not, it is the flight that counts
    r.ref.tick(t);
  }
  ASSERT_TRUE(r.ref.finished());
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Blocked);
  EXPECT_EQ(r.ref.verdict().help_requests, 1);
  EXPECT_TRUE(r.ref.verdict().as_expected());

  Room creeping(0.35, p);  // still getting closer at the end: timed out, not blocked
  creeping.begin({2.5, 1.2}, {2.5, 4.8}, true);
  for (int k = 0; k <= 500; ++k)
    creeping.ref.on_state(k * 0.02, Vec2(2.5, 1.2 + 0.0025 * k), 0.12), creeping.ref.tick(k * 0.02);
  EXPECT_EQ(creeping.ref.verdict().outcome, app::Outcome::TimedOut);

  Room wide(0.7, p);  // stalled where no passage needs help (a 1.4 m door): timed out, a fault of the system
  wide.begin({2.5, 1.2}, {2.5, 4.8}, true);
  for (int k = 0; k <= 500; ++k) wide.ref.on_state(k * 0.02, Vec2(2.5, 2.0), 0.0), wide.ref.tick(k * 0.02);
  EXPECT_EQ(wide.ref.verdict().outcome, app::Outcome::TimedOut);
}

TEST(TrialReferee, HoldingToTheTimeoutALaterContactStillCounts) {
  app::RefereeParams p;
  p.timeout = 10;
  p.run_to_timeout = true;
  Room r(0.35, p);
  r.begin({1.0, 1.2}, {1.0, 2.0});
  r.ref.on_state(2.0, {1.0, 2.0}, 0.0);
  EXPECT_TRUE(r.ref.active()) << "arrived, now it must hold";
  r.ref.on_state(6.0, {1.0, 2.74}, 0.8);
  EXPECT_EQ(r.ref.verdict().outcome, app::Outcome::Collided);
  Room held(0.35, p);
  held.begin({1.0, 1.2}, {1.0, 2.0});
  for (int k = 0; k <= 500; ++k) held.ref.on_state(2.0 + k * 0.02, {1.0, 2.0}, 0.0), held.ref.tick(2.0 + k * 0.02);
  EXPECT_EQ(held.ref.verdict().outcome, app::Outcome::Reached);
  EXPECT_DOUBLE_EQ(held.ref.verdict().time_to_goal(), 2.0) << "the arrival time, not the timeout";
}

TEST(RunSummary, SuccessMeansEveryTrialAsExpectedAndNoContact) {
  std::vector<app::TrialVerdict> v(2);
  v[0].outcome = v[0].expected = app::Outcome::Reached;
  v[1].outcome = v[1].expected = app::Outcome::Redefined;
  v[0].min_clearance = 0.4;
  v[1].min_clearance = 0.5;
  auto s = app::summarise(v);
  EXPECT_TRUE(s.success());
  EXPECT_EQ(s.outcome, "mixed");
  const std::string json = app::summary_json(s, 0.26);
  EXPECT_NE(json.find("\"min_gap_m\":0.140"), std::string::npos) << json;
  EXPECT_NE(json.find("\"redefined\":1"), std::string::npos) << json;
  v[1].outcome = app::Outcome::Collided;
  v[1].expected = app::Outcome::Collided;  // even an expected crash is a failure
  EXPECT_FALSE(app::summarise(v).success());
}

TEST(RunSummary, WilsonIntervalOfTheThesisOneCrashIn22) {
  // The thesis: 21 of 22 trials without collision. 1/22 = 4.5 %, 95 % Wilson interval 0.8-21.8 %.
  const auto ci = app::wilson_interval(1, 22);
  EXPECT_NEAR(ci.lo, 0.0081, 0.0005);
  EXPECT_NEAR(ci.hi, 0.2180, 0.0010);
  const auto none = app::wilson_interval(0, 500);
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_NEAR(none.hi, 0.00762, 0.0001) << "0 of 500: at most 0.76 %";
}

// A run stopped from outside (Ctrl-C) ends the trial in progress as interrupted, not as timed
// out (a correct, safe run must not read as a failure of the flight); a trial bounded from
// outside (the lockstep guard) still ends timed out. Mutation checked: interrupt() ending the
// trial timed out (the previous monitor) fails the first expectation.
TEST(TrialReferee, AnInterruptedTrialIsInterruptedNotTimedOut) {
  Room a(0.35), b(0.35);
  a.begin({2.5, 1.2}, {2.5, 4.8});
  b.begin({2.5, 1.2}, {2.5, 4.8});
  a.ref.interrupt(3.0);
  b.ref.abort(3.0);
  EXPECT_EQ(a.ref.verdict().outcome, app::Outcome::Interrupted);
  EXPECT_STREQ(app::to_string(a.ref.verdict().outcome), "interrupted");
  EXPECT_EQ(b.ref.verdict().outcome, app::Outcome::TimedOut);
  const auto s = app::summarise({a.ref.verdict(), b.ref.verdict()});
  EXPECT_EQ(s.interrupted, 1);
  EXPECT_EQ(s.timed_out, 1);
}
