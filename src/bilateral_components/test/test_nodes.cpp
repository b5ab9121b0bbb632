// The components' behaviour without DDS, in milliseconds: the node classes the executables,
// the lockstep runner and these tests share, driven with injected time and messages. Each
// watchdog (state-loss hover, stale input zero cmd_vel, cmd_timeout hover), target rejection,
// the r_s bounds with the publisher named, the re-plan on r_s, haptic cue filtering and target
// selection by gesture, and the simulated operator repeating a selection nothing took up.
#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>

#include <vector>

#include "bilateral_app/convert.hpp"
#include "node_test_support.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"
#include "bilateral_nodes/path_generator_node.hpp"
#include "bilateral_nodes/position_controller_node.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"
#include "bilateral_nodes/task_manager_node.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;
namespace nodes = bilateral::nodes;
namespace msg = bilateral_msgs::msg;
namespace WC = bilateral_msgs::msg::Warning_Constants;

namespace {
const std::string kConfig = std::string(CONFIG_DIR) + "/components/";
app::Scenario door() { return app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml"); }
bilateral::io::YamlDoc cfg(const std::string& component) {
  return bilateral::io::YamlDoc::load(kConfig + component + ".yaml");
}

nav_msgs::msg::Odometry odom(double x, double y, double stamp = 0) {
  core::UavState s;
  s.position = {x, y, 1.0};
  return app::to_odometry(s, nodes::stamp_from_seconds(stamp));
}
// A path up the door room's centre line (x = 2.5) through these y.
nav_msgs::msg::Path path_through_the_door(std::initializer_list<double> ys) {
  nav_msgs::msg::Path path;
  for (double y : ys) {
    geometry_msgs::msg::PoseStamped ps;
    ps.pose().position(app::point({2.5, y}, 1.0));
    path.poses().push_back(ps);
  }
  return path;
}
geometry_msgs::msg::PointStamped point(double x, double y) {
  geometry_msgs::msg::PointStamped p;
  p.point(app::point({x, y}));
  return p;
}
msg::SafetyDistance r_s(double v, const std::string& by) {
  msg::SafetyDistance s;
  s.r_s(v);
  s.set_by(by);
  return s;
}
using bilateral::test::count_code;
using bilateral::test::Sink;
}  // namespace

TEST(SetpointSelectorNode, StateLossHoversAtTheLastPositionWithOneWarningAndRecovers) {
  const app::Scenario sc = door();
  Sink<msg::Setpoint> sp;
  Sink<msg::Warning> warn;
  nodes::SetpointSelectorNode n(sc, app::selector_config(cfg("setpoint_selector")), {sp.out(), warn.out()},
                                nodes::stamp_from_seconds);
  n.on_path(path_through_the_door({1.2, 2.0, 3.0, 4.0, 4.8}), 0.0);
  for (int k = 0; k < 50; ++k) n.on_state(odom(2.5, 1.2 + 0.004 * k), 0.01 * k);  // 0.5 s of state
  const std::size_t live = sp.got.size();
  EXPECT_GE(live, 20u) << "50 Hz of setpoints from 100 Hz of state";
  EXPECT_FALSE(sp.got.back().hover());
  for (double t = 0.5; t < 2.0; t += n.tick_period()) n.tick(t);  // no state for 1.5 s
  EXPECT_TRUE(n.state_lost());
  EXPECT_EQ(count_code(warn.got, WC::STATE_LOST, true), 1) << "one warning per loss";
  ASSERT_GT(sp.got.size(), live + 50);
  for (std::size_t k = live + 10; k < sp.got.size(); ++k) {
    EXPECT_TRUE(sp.got[k].hover());
    EXPECT_NEAR(sp.got[k].x_sp().y(), 1.2 + 0.004 * 49, 1e-9) << "holds the last known position";
  }
  n.on_state(odom(2.5, 1.4), 2.0);
  EXPECT_FALSE(n.state_lost());
  EXPECT_EQ(count_code(warn.got, WC::STATE_LOST, false), 1) << "restored once";
}

// Which state samples the selector computes on is decided by the stream's stamps, not by when
// each arrived: a sample delayed on the way (here 3 ms, then 9 ms) still leaves the selection on
// every second sample, so a replay of the recorded stream selects the same samples. Mutation:
// pacing on the arrival time selects the 9 ms late sample 41 (then 44, not 42). A path or r_s
// change selects once more without shifting the phase.
TEST(SetpointSelectorNode, SelectsEverySecondSampleOfTheStreamByItsStampsDespiteArrivalJitter) {
  const app::Scenario sc = door();
  Sink<msg::Setpoint> sp;
  Sink<msg::Warning> warn;
  nodes::SetpointSelectorNode n(sc, app::selector_config(cfg("setpoint_selector")), {sp.out(), warn.out()},
                                nodes::stamp_from_seconds);
  n.on_path(path_through_the_door({1.2, 2.0, 3.0}), 0.0);
  sp.got.clear();
  std::vector<int> selected;
  for (int k = 0; k < 60; ++k) {
    const double stamp = 100.0 + 0.01 * k;
    const double delay = k == 19 ? 0.003 : (k == 41 ? 0.009 : 0.0005);
    if (k == 30) n.on_safety_distance(r_s(0.40, "parameter_handler"), "", stamp - 0.005);
    const std::size_t before = sp.got.size();
    n.on_state(odom(2.5, 1.2 + 0.001 * k, stamp), 0.01 * k + delay);
    if (sp.got.size() > before) selected.push_back(k);
  }
  std::vector<int> every_second;
  for (int k = 0; k < 60; k += 2) every_second.push_back(k);
  EXPECT_EQ(selected, every_second);
  EXPECT_EQ(sp.got.size(), every_second.size() + 1) << "one more on the r_s change";
}

TEST(SetpointSelectorNode, AnRsOutsideTheLimitsIsRefusedWithThePublisherNamedAndNeverReachesTheCore) {
  const app::Scenario sc = door();
  Sink<msg::Setpoint> sp;
  Sink<msg::Warning> warn;
  nodes::SetpointSelectorNode n(sc, app::selector_config(cfg("setpoint_selector")), {sp.out(), warn.out()},
                                nodes::stamp_from_seconds);
  n.on_state(odom(2.5, 1.2), 0.0);
  EXPECT_DOUBLE_EQ(n.selector().r_s(), sc.r_o) << "conservative until told otherwise";
  for (double bad : {0.05, 0.30, 0.63, std::nan(""), -1.0}) {
    n.on_safety_distance(r_s(bad, "ros2_tool"), "01.0f.aa.bb", 0.1);
    EXPECT_DOUBLE_EQ(n.selector().r_s(), sc.r_o) << bad;
  }
  ASSERT_EQ(count_code(warn.got, WC::UNSAFE_VALUE_REFUSED, true), 5);
  EXPECT_NE(warn.got[0].text().find("'ros2_tool' (DDS writer 01.0f.aa.bb)"), std::string::npos) << warn.got[0].text();
  n.on_safety_distance(r_s(0.40, "parameter_handler"), "", 0.2);
  EXPECT_DOUBLE_EQ(n.selector().r_s(), 0.40);
  EXPECT_EQ(count_code(warn.got, WC::UNSAFE_VALUE_REFUSED, true), 5);
}

TEST(PositionControllerNode, StaleSetpointOrStateGivesTheZeroHoverCommand) {
  Sink<geometry_msgs::msg::Twist> cmd;
  nodes::PositionControllerNode n(app::controller_config(cfg("position_controller"), door()), nullptr, {cmd.out()});
  msg::Setpoint s;
  s.x_sp(app::point({3.5, 1.2}, 1.0));
  n.on_state(odom(2.5, 1.2), 0.00);
  n.on_setpoint(s, 0.01);
  ASSERT_EQ(cmd.got.size(), 1u);
  EXPECT_GT(cmd.got.back().linear().x(), 0.05) << "1 m ahead: forward";
  n.tick(0.05);
  EXPECT_EQ(cmd.got.size(), 1u) << "fresh input: the watchdog is quiet";
  n.tick(0.5);  // nothing for 0.49 s (timeout 0.2 s)
  ASSERT_EQ(cmd.got.size(), 2u);
  EXPECT_EQ(cmd.got.back().linear().x(), 0.0);
  EXPECT_EQ(cmd.got.back().linear().y(), 0.0);
  EXPECT_EQ(cmd.got.back().angular().z(), 0.0);
  EXPECT_TRUE(n.hovering());
  n.on_setpoint(s, 0.6);  // the setpoint returns, the state is still stale: no command from it
  EXPECT_EQ(cmd.got.size(), 2u);
}

TEST(UavSimNode, ACommandOlderThanTheTimeoutIsAHoverAndAContactIsOneCollision) {
  const app::Scenario sc = door();
  app::SimConfig sim = app::sim_config(cfg("uav_sim"), sc);
  sim.model.disturbance_intensity = 0;
  Sink<nav_msgs::msg::Odometry> state;
  Sink<msg::Warning> warn;
  nodes::UavSimNode n(sc, sim, 1, {2.5, 1.2, 1.0}, {state.out(), warn.out()}, nodes::stamp_from_seconds);
  geometry_msgs::msg::Twist fwd;
  fwd.linear().x(0.5);
  int ticks = 0;
  double t = 0;
  auto step = [&] {
    n.tick(t);
    ++ticks;
    t = ticks * n.tick_period();
  };
  while (t < 1.0) {
    n.on_cmd_vel(fwd, t);
    step();
  }
  const double v_flying = n.model().state().velocity.norm();
  EXPECT_GT(v_flying, 0.2);
  while (t < 4.0) step();  // commands stop
  EXPECT_LT(n.model().state().velocity.norm(), 0.05) << "the cmd_timeout hover stops it";
  EXPECT_EQ(count_code(warn.got, WC::COLLISION, true), 0);
  geometry_msgs::msg::Twist north;
  north.linear().y(1.0);  // into the wall at y = 3
  while (t < 12.0) {
    n.on_cmd_vel(north, t);
    step();
  }
  EXPECT_TRUE(n.model().crashed());
  EXPECT_EQ(count_code(warn.got, WC::COLLISION, true), 1) << "reported once";
  EXPECT_EQ(state.got.size(), static_cast<std::size_t>(ticks)) << "the crashed state keeps coming";
}

TEST(PathGeneratorNode, TargetsInAWallOrOutsideTheMapAreRejectedAndThePreviousPathKept) {
  const app::Scenario sc = door();
  Sink<nav_msgs::msg::OccupancyGrid> map;
  Sink<nav_msgs::msg::Path> path;
  Sink<msg::Warning> warn;
  Sink<msg::FleetPosition> fleet1;
  nodes::PathGeneratorNode n(sc, app::planner_config(cfg("path_generator"), sc),
                             {map.out(), path.out(), warn.out(), fleet1.out()}, nodes::stamp_from_seconds);
  n.start(0);
  EXPECT_EQ(map.got.size(), 1u);
  n.on_target(point(2.5, 4.8), 0.1);
  EXPECT_TRUE(path.got.empty()) << "no state yet: the target waits";
  n.on_state(odom(2.5, 1.2), 0.2);
  ASSERT_EQ(path.got.size(), 1u);
  for (auto bad : {point(1.0, 3.0), point(1.0, 3.1), point(7.0, 1.0), point(0.1, 0.1)}) n.on_target(bad, 0.3);
  EXPECT_EQ(path.got.size(), 1u);
  EXPECT_EQ(count_code(warn.got, WC::TARGET_REJECTED, true), 4);
  EXPECT_EQ(n.rejected_targets(), 4);
  n.on_safety_distance(r_s(0.40, "parameter_handler"), 0.4);
  EXPECT_EQ(path.got.size(), 1u) << "aware mode: r_s does not move the path";
  const double end_y = path.got.back().poses().back().pose().position().y();
  EXPECT_NEAR(end_y, 4.8, 0.05) << "the kept path still goes to the accepted target";
}

TEST(PathGeneratorNode, InTheInfluencedModeEveryAcceptedChangeOfRsReplansAndAnUnsafeOneIsIgnored) {
  const app::Scenario sc = door();
  app::PlannerConfig pc = app::planner_config(cfg("path_generator"), sc);
  pc.mode = core::RsMode::InfluencedByRs;
  Sink<nav_msgs::msg::OccupancyGrid> map;
  Sink<nav_msgs::msg::Path> path;
  Sink<msg::Warning> warn;
  Sink<msg::FleetPosition> fleet2;
  nodes::PathGeneratorNode n(sc, pc, {map.out(), path.out(), warn.out(), fleet2.out()}, nodes::stamp_from_seconds);
  n.on_state(odom(2.5, 1.2), 0.0);
  n.on_target(point(2.5, 4.8), 0.0);
  ASSERT_EQ(path.got.size(), 1u);
  n.on_safety_distance(r_s(0.40, "parameter_handler"), 1.0);
  EXPECT_EQ(path.got.size(), 2u);
  EXPECT_EQ(n.replans_on_r_s(), 1);
  EXPECT_DOUBLE_EQ(n.r_s(), 0.40);
  n.on_safety_distance(r_s(0.05, "ros2_tool"), 2.0);
  EXPECT_EQ(path.got.size(), 2u) << "an r_s below r_i never reaches the planner";
  EXPECT_DOUBLE_EQ(n.r_s(), 0.40);
}

// Influenced by r_s (Fig. 7 left), the door is a wall at r_s = r_o: the target is redefined in
// front of it, and since a lower r_s opens the door the node asks for help (a cue the operator
// feels), once, instead of a plain redefinition; lowering r_s step by step re-plans until the
// path goes through and the request is withdrawn. A target no r_s makes reachable (the closed
// box of unreachable.yaml) is a redefinition without help. Mutation checked: without the help
// request (the previous node) no HELP_REQUESTED_BLOCKED is raised and no operator is asked.
TEST(PathGeneratorNode, InfluencedModeAsksForALowerRsWhenOnlyThatOpensThePassage) {
  const app::Scenario sc = door();
  app::PlannerConfig pc = app::planner_config(cfg("path_generator"), sc);
  pc.mode = core::RsMode::InfluencedByRs;
  Sink<nav_msgs::msg::OccupancyGrid> map;
  Sink<nav_msgs::msg::Path> path;
  Sink<msg::Warning> warn;
  Sink<msg::FleetPosition> fleet3;
  nodes::PathGeneratorNode n(sc, pc, {map.out(), path.out(), warn.out(), fleet3.out()}, nodes::stamp_from_seconds);
  n.on_state(odom(2.5, 1.2), 0.0);
  n.on_target(point(2.5, 4.8), 0.0);
  ASSERT_EQ(path.got.size(), 1u);
  EXPECT_LT(path.got.back().poses().back().pose().position().y(), 4.0) << "redefined in front of the door";
  EXPECT_EQ(count_code(warn.got, WC::HELP_REQUESTED_BLOCKED, true), 1);
  EXPECT_EQ(count_code(warn.got, WC::TARGET_UNREACHABLE_REDEFINED, true), 0);
  double r = sc.r_o;
  for (int step = 1; step < 12 && path.got.back().poses().back().pose().position().y() < 4.0; ++step) {
    r = sc.r_o - step * (sc.r_o - sc.r_i) / 11;
    n.on_safety_distance(r_s(r, "parameter_handler"), step);
  }
  EXPECT_NEAR(path.got.back().poses().back().pose().position().y(), 4.8, 0.05) << "through the door at r_s " << r;
  EXPECT_EQ(count_code(warn.got, WC::HELP_REQUESTED_BLOCKED, true), 1) << "asked once, the cue repeats it";
  EXPECT_EQ(count_code(warn.got, WC::HELP_REQUESTED_BLOCKED, false), 1) << "withdrawn when the path opens";

  const app::Scenario box = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/unreachable.yaml");
  app::PlannerConfig bpc = app::planner_config(cfg("path_generator"), box);
  bpc.mode = core::RsMode::InfluencedByRs;
  Sink<msg::Warning> bwarn;
  Sink<nav_msgs::msg::Path> bpath;
  Sink<msg::FleetPosition> fleet4;
  nodes::PathGeneratorNode b(box, bpc, {map.out(), bpath.out(), bwarn.out(), fleet4.out()}, nodes::stamp_from_seconds);
  b.on_state(odom(box.start.x(), box.start.y()), 0.0);
  b.on_target(point(box.targets.at(0).x(), box.targets.at(0).y()), 0.0);
  EXPECT_EQ(count_code(bwarn.got, WC::TARGET_UNREACHABLE_REDEFINED, true), 1);
  EXPECT_EQ(count_code(bwarn.got, WC::HELP_REQUESTED_BLOCKED, true), 0) << "no r_s opens it: no help to ask for";
}

TEST(ParameterHandlerNode, AFistWithArmRollMovesTheLevelAndReleasingKeepsIt) {
  const app::Scenario sc = door();
  Sink<msg::SafetyDistance> out;
  nodes::ParameterHandlerNode n(app::parameter_handler_config(cfg("parameter_handler"), sc), {out.out()},
                                nodes::stamp_from_seconds);
  n.start(0);
  ASSERT_EQ(out.got.size(), 1u);
  EXPECT_DOUBLE_EQ(out.got[0].r_s(), sc.r_o) << "starts conservative";
  msg::MyoState m;
  m.on_arm(true);
  m.pose(static_cast<uint8_t>(core::Pose::Fist));
  m.roll(9);
  n.on_myo(m, 0.1);
  for (int roll = 10; roll <= 15; ++roll) {  // a higher roll value lowers r_s (invert_roll false)
    m.roll(static_cast<uint8_t>(roll));
    n.on_myo(m, 0.2);
  }
  m.pose(static_cast<uint8_t>(core::Pose::Rest));
  n.on_myo(m, 0.3);
  ASSERT_GE(out.got.size(), 2u);
  EXPECT_LT(out.got.back().r_s(), sc.r_o);
  EXPECT_GE(out.got.back().r_s(), sc.r_i);
  const double kept = out.got.back().r_s();
  m.roll(3);
  n.on_myo(m, 0.4);  // rolling without a fist changes nothing
  EXPECT_DOUBLE_EQ(out.got.back().r_s(), kept);
}

TEST(FeedbackGeneratorNode, OnlyTheConfiguredCodesAreFeltRepeatedWhileTheyHold) {
  Sink<msg::HapticCue> cues;
  nodes::FeedbackGeneratorNode n(app::feedback_config(cfg("feedback_generator")), {cues.out()},
                                 nodes::stamp_from_seconds);
  msg::Warning breach;
  breach.code(WC::SAFETY_DISTANCE_BREACHED);
  breach.active(true);
  msg::Warning help;
  help.code(WC::HELP_REQUESTED_BLOCKED);
  help.active(true);
  n.on_warning(breach, 0.0);
  n.on_warning(help, 0.0);
  for (double t = 0; t < 7.0; t += n.tick_period()) n.tick(t);
  ASSERT_EQ(cues.got.size(), 3u) << "at 0, 3 and 6 s";
  for (const auto& c : cues.got) EXPECT_EQ(c.warning_code(), WC::HELP_REQUESTED_BLOCKED);
  help.active(false);
  n.on_warning(help, 7.0);
  for (double t = 7.0; t < 12.0; t += n.tick_period()) n.tick(t);
  EXPECT_EQ(cues.got.size(), 3u) << "solved: no more cues";
}

TEST(TaskManagerNode, FingersSpreadSelectsTheFreshHandPositionInTheMapFrame) {
  Sink<geometry_msgs::msg::PointStamped> targets;
  app::TaskManagerConfig tc = app::task_manager_config(cfg("task_manager"));
  tc.hand_offset = {1.0, 2.0};
  nodes::TaskManagerNode n(tc, {targets.out()}, nodes::stamp_from_seconds);
  msg::Gesture spread;
  spread.gesture(static_cast<uint8_t>(core::Pose::FingersSpread));
  n.on_gesture(spread, 0.0);
  EXPECT_TRUE(targets.got.empty()) << "no hand position yet";
  n.on_hand(point(0.5, 0.25), 1.0);
  n.on_gesture(spread, 1.1);
  ASSERT_EQ(targets.got.size(), 1u);
  EXPECT_DOUBLE_EQ(targets.got[0].point().x(), 1.5);
  EXPECT_DOUBLE_EQ(targets.got[0].point().y(), 2.25);
  n.on_gesture(spread, 3.0);  // the hand is 2 s old
  EXPECT_EQ(targets.got.size(), 1u);
}

TEST(OperatorSimNode, SelectsTheTargetAgainWhenNoTargetConfirmsItWithinConfirmTimeout) {
  const app::Scenario sc = door();
  const app::OperatorConfig oc = app::operator_config(cfg("operator_sim"), sc, "attentive");
  ASSERT_DOUBLE_EQ(oc.confirm_timeout, 2.0);
  auto spreads = [](const std::vector<msg::Gesture>& gs) {
    int n = 0;
    for (const auto& g : gs) n += g.gesture() == static_cast<uint8_t>(core::Pose::FingersSpread) ? 1 : 0;
    return n;
  };
  for (const bool confirmed : {false, true}) {
    Sink<geometry_msgs::msg::PointStamped> click, hand;
    Sink<msg::MyoState> myo;
    Sink<msg::Gesture> gestures;
    nodes::OperatorSimNode n(sc, oc, app::make_trial_plan(sc, 1, 1), false,
                             {click.out(), hand.out(), myo.out(), gestures.out()}, nodes::stamp_from_seconds, 0.0);
    double t = 0;
    for (; t < oc.start_delay + 0.5; t += 0.01) n.tick(t);  // start delay, point, spread the fingers
    ASSERT_EQ(spreads(gestures.got), 1) << "the first selection";
    if (confirmed) n.on_target(point(2.5, 4.8), t);  // the task manager took it up
    for (; t < oc.start_delay + 0.5 + oc.confirm_timeout + 0.5; t += 0.01) n.tick(t);
    // Lost (its readers not yet discovered): selected once more, after confirm_timeout.
    EXPECT_EQ(spreads(gestures.got), confirmed ? 1 : 2) << (confirmed ? "confirmed" : "lost");
    EXPECT_EQ(n.reselections(), confirmed ? 0 : 1);
    EXPECT_EQ(n.targets_set(), 1u);
    EXPECT_EQ(n.first_target_after() >= 0, confirmed);
  }
}

TEST(OperatorSimNode, OneSupervisorForTwoUavsSelectsTheirTargetsOneAfterTheOther) {
  // operator_sim --fleet: both UAVs' targets are due at once; the supervisor serves the first to
  // ask, and turns to the second only once the first has nothing left to do (its target taken up).
  const app::Scenario sc = door();
  const app::OperatorConfig oc = app::operator_config(cfg("operator_sim"), sc, "attentive");
  auto attention = std::make_shared<nodes::Attention>();
  struct Uav {
    Sink<geometry_msgs::msg::PointStamped> click, hand;
    Sink<msg::MyoState> myo;
    Sink<msg::Gesture> gestures;
    std::unique_ptr<nodes::OperatorSimNode> node;
  };
  Uav a, b;
  for (Uav* u : {&a, &b}) {
    u->node = std::make_unique<nodes::OperatorSimNode>(
        sc, oc, app::make_trial_plan(sc, 1, 1), false,
        nodes::OperatorSimNode::Outputs{u->click.out(), u->hand.out(), u->myo.out(), u->gestures.out()},
        nodes::stamp_from_seconds, 0.0);
    u->node->share_attention(attention, u == &a ? 0 : 1, u == &a ? "uav1" : "uav2");
  }
  double t = 0;
  for (; t < oc.start_delay + 1.0; t += 0.01) {
    a.node->tick(t);
    b.node->tick(t);
  }
  EXPECT_EQ(a.gestures.got.size(), 2u) << "uav1 served: fingers-spread and rest";
  EXPECT_TRUE(b.gestures.got.empty()) << "uav2 waits";
  EXPECT_TRUE(b.hand.got.empty()) << "the one hand points for uav1 only";
  EXPECT_EQ(attention->served(), 0);
  a.node->on_target(point(2.5, 4.8), t);  // uav1's task manager took it up
  for (const double end = t + 1.0; t < end; t += 0.01) {
    a.node->tick(t);
    b.node->tick(t);
  }
  EXPECT_EQ(b.gestures.got.size(), 2u) << "then uav2";
  EXPECT_EQ(a.gestures.got.size(), 2u);
  EXPECT_EQ(attention->served(), 1);
  EXPECT_EQ(attention->handovers(), 1);
  EXPECT_EQ(a.node->reselections() + b.node->reselections(), 0);
}
