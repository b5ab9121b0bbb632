// The fleet's behaviours of the nodes, in milliseconds and without DDS: the planner publishes its
// UAV's position on /fleet/position and plans around the others (a disc of their radius at
// their position), holds where another UAV blocks the way and goes on when it clears; the
// referee judges two discs touching as a crash. Mutations checked: keep_apart off (the path runs
// straight through the other UAV) fails PlansAroundAnotherUavInItsWay; a planner that goes to
// the closest point instead of holding fails HoldsWhileAnotherUavStandsInTheDoor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bilateral_app/convert.hpp"
#include "node_test_support.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_app/trial_referee.hpp"
#include "bilateral_io/yaml_access.hpp"
#include "bilateral_nodes/mission_monitor_node.hpp"
#include "bilateral_nodes/path_generator_node.hpp"

namespace app = bilateral::app;
namespace core = bilateral::core;
namespace nodes = bilateral::nodes;
namespace msg = bilateral_msgs::msg;
namespace WC = bilateral_msgs::msg::Warning_Constants;

namespace {
// The door room as a shared room (the `room` key fleet_scenarios writes).
app::Scenario door() {
  app::Scenario sc = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml");
  sc.room = "door";
  return sc;
}
app::PlannerConfig planner(const app::Scenario& sc) {
  return app::planner_config(bilateral::io::YamlDoc::load(std::string(CONFIG_DIR) + "/components/path_generator.yaml"),
                             sc);
}
nav_msgs::msg::Odometry odom(double x, double y) {
  core::UavState s;
  s.position = {x, y, 1.0};
  return app::to_odometry(s, nodes::stamp_from_seconds(0));
}
geometry_msgs::msg::PointStamped point(double x, double y) {
  geometry_msgs::msg::PointStamped p;
  p.point(app::point({x, y}));
  return p;
}
msg::FleetPosition other(const std::string& uav, double x, double y, double vx = 0, double vy = 0,
                         bool holding = false) {
  msg::FleetPosition p;
  p.holding(holding);
  p.room("door");
  p.uav(uav);
  p.position(app::point({x, y}, 1.0));
  p.velocity().x(vx);
  p.velocity().y(vy);
  const double radius = 0.26;
  p.radius(radius);
  return p;
}
using bilateral::test::count_code;
using bilateral::test::Sink;
// The least distance from c to the polyline of a path.
double distance_to(const nav_msgs::msg::Path& path, const core::Vec2& c) {
  double d = 1e9;
  const auto& ps = path.poses();
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const core::Vec2 a = app::vec2(ps[k].pose().position());
    const core::Vec2 b = app::vec2(ps[std::min(k + 1, ps.size() - 1)].pose().position());
    d = std::min(d, (core::closest_point(core::Segment{a, b}, c) - c).norm());
  }
  return d;
}

struct Planner {
  app::Scenario sc = door();
  app::PlannerConfig pc = planner(sc);
  Sink<nav_msgs::msg::OccupancyGrid> map;
  Sink<nav_msgs::msg::Path> path;
  Sink<msg::Warning> warn;
  Sink<msg::FleetPosition> fleet;
  std::unique_ptr<nodes::PathGeneratorNode> node;
  explicit Planner(bool keep_apart = true, const std::string& name = "/uav1") {
    pc.keep_apart = keep_apart;
    node = std::make_unique<nodes::PathGeneratorNode>(
        sc, pc, nodes::PathGeneratorNode::Outputs{map.out(), path.out(), warn.out(), fleet.out()},
        nodes::stamp_from_seconds, name);
  }
};
}  // namespace

TEST(FleetPlanner, PublishesItsPositionAtTheFleetRateAndIgnoresItsOwn) {
  Planner p;
  for (int k = 0; k < 100; ++k) p.node->on_state(odom(2.5, 1.2), k * 0.01);  // 1 s of the 100 Hz state
  EXPECT_EQ(p.fleet.got.size(), 50u) << "fleet_rate_hz 50";
  EXPECT_EQ(p.fleet.got.back().uav(), "/uav1");
  EXPECT_DOUBLE_EQ(p.fleet.got.back().radius(), p.sc.uav_radius);
  EXPECT_EQ(p.fleet.got.back().room(), "door");
  p.node->on_fleet_position(other("/uav1", 2.5, 2.0), 1.0);  // its own, back from the topic
  p.node->on_state(odom(2.5, 1.2), 1.5);
  EXPECT_EQ(p.node->uavs_kept_apart(), 0u);
  p.node->on_target(point(2.5, 4.8), 1.5);
  auto elsewhere = other("/uav2", 2.5, 2.0);  // in a copy of the room of its own
  elsewhere.room("door/uav2");
  p.node->on_fleet_position(elsewhere, 1.6);
  p.node->on_state(odom(2.5, 1.2), 1.7);
  EXPECT_EQ(p.node->uavs_kept_apart(), 0u) << "another room's UAV is no obstacle";
  // Without a room key every UAV flies a copy of its own.
  app::Scenario alone = app::load_scenario(std::string(CONFIG_DIR) + "/scenarios/door.yaml");
  EXPECT_EQ(app::fleet_room(alone, "/uav2"), "door/uav2");
}

TEST(FleetPlanner, PlansAroundAnotherUavInItsWay) {
  for (bool keep_apart : {true, false}) {
    Planner p(keep_apart);
    p.node->on_state(odom(2.5, 1.2), 0.0);
    p.node->on_target(point(2.5, 4.8), 0.0);
    ASSERT_EQ(p.path.got.size(), 1u);
    // UAV 2 hovers on the straight way, 0.8 m ahead, in the open room below the walls.
    const core::Vec2 c(2.5, 2.0);
    p.node->on_fleet_position(other("/uav2", c.x(), c.y()), 0.3);
    p.node->on_state(odom(2.5, 1.2), 0.31);
    if (!keep_apart) {
      EXPECT_EQ(p.path.got.size(), 1u) << "no re-plan";
      EXPECT_LT(distance_to(p.path.got.back(), c), 0.01) << "straight through UAV 2";
      continue;
    }
    ASSERT_EQ(p.path.got.size(), 2u) << "re-planned around UAV 2";
    EXPECT_EQ(p.node->uavs_kept_apart(), 1u);
    // Its disc and UAV 2's apart by the hard clearance the planner keeps from any obstacle.
    EXPECT_GE(distance_to(p.path.got.back(), c), 0.26 + p.sc.hard_clearance - 0.01);
    EXPECT_NEAR(p.path.got.back().poses().back().pose().position().y(), 4.8, 0.05) << "still to the target";
    // UAV 2 moves off the way: the plan follows (at most fleet_replan_hz).
    p.node->on_fleet_position(other("/uav2", 0.6, 0.6), 0.35);
    p.node->on_state(odom(2.5, 1.2), 0.36);
    EXPECT_EQ(p.path.got.size(), 2u) << "within 1 / fleet_replan_hz of the last plan";
    p.node->on_fleet_position(other("/uav2", 0.6, 0.6), 0.45);
    p.node->on_state(odom(2.5, 1.2), 0.46);
    ASSERT_EQ(p.path.got.size(), 3u);
    EXPECT_EQ(p.node->uavs_kept_apart(), 0u) << "far from the way";
    EXPECT_LT(distance_to(p.path.got.back(), c), 0.01) << "straight again";
  }
}

// fleet_margin widens the disc the planner keeps its clearance from: the path passes the other
// UAV that much further away. Mutation checked: the margin left out of the planned disc fails
// both bounds.
TEST(FleetPlanner, AMarginWidensTheDiscPlannedAround) {
  const core::Vec2 c(2.5, 2.0);
  double gap[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    Planner p;
    p.pc.fleet_margin = k == 0 ? 0.0 : 0.2;
    p.node = std::make_unique<nodes::PathGeneratorNode>(
        p.sc, p.pc, nodes::PathGeneratorNode::Outputs{p.map.out(), p.path.out(), p.warn.out(), p.fleet.out()},
        nodes::stamp_from_seconds, "/uav1");
    p.node->on_state(odom(2.5, 1.2), 0.0);
    p.node->on_target(point(2.5, 4.8), 0.0);
    p.node->on_fleet_position(other("/uav2", c.x(), c.y()), 0.3);
    p.node->on_state(odom(2.5, 1.2), 0.31);
    ASSERT_EQ(p.path.got.size(), 2u) << "re-planned around UAV 2";
    gap[k] = distance_to(p.path.got.back(), c);
    EXPECT_GE(gap[k], 0.26 + p.pc.fleet_margin + p.sc.hard_clearance - 0.01);
  }
  EXPECT_GT(gap[1], gap[0] + 0.15) << gap[1] << " vs " << gap[0];
}

TEST(FleetPlanner, HoldsWhileAnotherUavStandsInTheDoorAndGoesOnWhenItLeaves) {
  Planner p;
  p.node->on_state(odom(2.5, 1.2), 0.0);
  p.node->on_fleet_position(other("/uav2", 2.5, 3.0), 0.0);  // in the 0.7 m opening
  p.node->on_state(odom(2.5, 1.2), 0.01);
  p.node->on_target(point(2.5, 4.8), 0.02);
  ASSERT_EQ(p.path.got.size(), 1u);
  EXPECT_TRUE(p.path.got.back().poses().empty()) << "holds where it is (an empty path), not in front of the door";
  EXPECT_TRUE(p.node->waiting_for_uav());
  EXPECT_EQ(count_code(p.warn.got, WC::WAY_BLOCKED_BY_UAV, true), 1);
  EXPECT_EQ(count_code(p.warn.got, WC::TARGET_UNREACHABLE_REDEFINED, true), 0) << "the map alone has a way";
  // UAV 2 keeps standing there (its position repeated): no new path, no new warning.
  for (int k = 1; k <= 20; ++k) {
    p.node->on_fleet_position(other("/uav2", 2.5, 3.0), 0.02 + k * 0.05);
    p.node->on_state(odom(2.5, 1.2), 0.03 + k * 0.05);
  }
  EXPECT_EQ(p.path.got.size(), 1u);
  EXPECT_EQ(count_code(p.warn.got, WC::WAY_BLOCKED_BY_UAV, true), 1);
  // It leaves through the door to the other side, far from the way: the path goes through.
  p.node->on_fleet_position(other("/uav2", 4.5, 5.5), 1.2);
  p.node->on_state(odom(2.5, 1.2), 1.25);
  ASSERT_EQ(p.path.got.size(), 2u);
  EXPECT_NEAR(p.path.got.back().poses().back().pose().position().y(), 4.8, 0.05);
  EXPECT_FALSE(p.node->waiting_for_uav());
  EXPECT_EQ(count_code(p.warn.got, WC::WAY_BLOCKED_BY_UAV, false), 1) << "withdrawn";
}

// Prioritised planning: UAV 1 heading for the door at 0.8 m/s, 1 m below it. UAV 2 (yields to
// UAV 1) keeps out of where UAV 1 goes within fleet_lookahead: the door is taken, it holds.
// UAV 1's own planner sees UAV 2, hovering, only where it is. Mutation checked: without the
// look-ahead (fleet_lookahead 0) UAV 2 heads for the door too, and the test fails.
TEST(FleetPlanner, TheLowerUavYieldsWhereTheHigherOneIsGoing) {
  for (const std::string name : {"/uav2", "/uav1"}) {
    Planner p(true, name);
    const std::string them = name == "/uav2" ? "/uav1" : "/uav3";
    p.node->on_state(odom(3.6, 2.0), 0.0);
    p.node->on_fleet_position(other(them, 2.5, 2.0, 0.0, 0.8), 0.0);
    p.node->on_state(odom(3.6, 2.0), 0.01);
    p.node->on_target(point(3.6, 4.8), 0.02);
    ASSERT_EQ(p.path.got.size(), 1u);
    if (name == "/uav2") {
      EXPECT_TRUE(p.path.got.back().poses().empty()) << "UAV 2 holds: the door is UAV 1's next second";
      EXPECT_TRUE(p.node->waiting_for_uav());
    } else {
      EXPECT_FALSE(p.path.got.back().poses().empty()) << "UAV 1 goes: UAV 3 yields to it";
      EXPECT_FALSE(p.node->waiting_for_uav());
    }
  }
  EXPECT_TRUE(app::fleet_priority("/uav2", "/uav10"));
  EXPECT_FALSE(app::fleet_priority("/uav10", "/uav2"));
  EXPECT_FALSE(app::fleet_priority("/uav1", "/uav1"));
}

// Each waiting for the other: UAV 2 holds in front of the door that UAV 1 stands in, and UAV 1
// says it holds too (for UAV 2, say, on the other side). After a second UAV 2 backs off
// fleet_retreat (1 m) along the way it came; with UAV 1 not holding it keeps holding. Without the
// back-off, 2 of the 12 fleet trials of Lockstep.AFleetSharingTheRoom... (seed 5: two UAVs
// crossing downwards side by side) ended with both UAVs blocked at the door.
TEST(FleetPlanner, ALowerUavInTheWayOfAHigherOneThatHoldsBacksOff) {
  for (bool higher_holds : {true, false}) {
    Planner p(true, "/uav2");
    double t = 0;
    for (double y = 1.2; y <= 2.41; y += 0.1, t += 0.1) p.node->on_state(odom(2.5, y), t);  // flew up to 2.4
    p.node->on_fleet_position(other("/uav1", 2.5, 3.0, 0, 0, higher_holds), t);
    p.node->on_state(odom(2.5, 2.4), t + 0.01);
    p.node->on_target(point(2.5, 4.8), t + 0.02);
    ASSERT_TRUE(p.node->waiting_for_uav());
    const std::size_t paths = p.path.got.size();
    for (int k = 1; k <= 15; ++k) {  // 1.5 s of UAV 1 standing there
      p.node->on_fleet_position(other("/uav1", 2.5, 3.0, 0, 0, higher_holds), t + 0.02 + 0.1 * k);
      p.node->on_state(odom(2.5, 2.4), t + 0.03 + 0.1 * k);
    }
    if (!higher_holds) {
      EXPECT_FALSE(p.node->backing_off());
      EXPECT_EQ(p.path.got.size(), paths) << "holds";
      continue;
    }
    EXPECT_TRUE(p.node->backing_off());
    ASSERT_EQ(p.path.got.size(), paths + 1);
    const auto& end = p.path.got.back().poses().back().pose().position();
    EXPECT_NEAR(end.x(), 2.5, 0.06);
    EXPECT_NEAR(end.y(), 1.4, 0.06) << "1 m back along its track";
  }
}

TEST(FleetPlanner, AnUavNotHeardOfForTheTimeoutIsNoObstacle) {
  Planner p;
  p.node->on_state(odom(2.5, 1.2), 0.0);
  p.node->on_target(point(2.5, 4.8), 0.0);
  p.node->on_fleet_position(other("/uav2", 2.5, 2.0), 0.1);
  p.node->on_state(odom(2.5, 1.2), 0.3);
  ASSERT_EQ(p.node->uavs_kept_apart(), 1u);
  p.node->on_state(odom(2.5, 1.2), 0.1 + p.pc.fleet_timeout + 0.05);  // nothing from UAV 2 since
  EXPECT_EQ(p.node->uavs_kept_apart(), 0u);
  EXPECT_LT(distance_to(p.path.got.back(), {2.5, 2.0}), 0.01);
}

TEST(FleetReferee, TwoDiscsTouchingIsACrashMeasuredFromBothStates) {
  const app::Scenario sc = door();
  app::TrialPlan plan;
  plan.start = {1.5, 1.2, 1.0};
  plan.targets = {{3.5, 1.2}};
  nodes::MissionMonitorNode::Options o;
  o.progress = false;
  o.scenario_targets = false;
  o.uav = "/uav1";
  nodes::MissionMonitorNode m(sc, plan, o, 0.0);
  m.on_state(odom(1.5, 1.2), 0.0);
  m.on_target(point(3.5, 1.2), 0.01);
  // UAV 2 at 0.6 m: a gap of 0.08 m between the discs; its own sample is ignored.
  m.on_fleet_position(other("/uav1", 1.5, 1.2), 0.02);
  m.on_fleet_position(other("/uav2", 2.1, 1.2), 0.02);
  m.on_state(odom(1.5, 1.2), 0.03);
  m.tick(0.04);
  EXPECT_EQ(m.status(), nodes::MissionMonitorNode::Status::Running);
  EXPECT_NEAR(m.referee().verdict().min_separation, 0.08, 1e-9);
  // A stale position is not judged: UAV 2's last sample 0.2 s old.
  m.on_state(odom(2.0, 1.2), 0.22);
  m.tick(0.23);
  EXPECT_EQ(m.status(), nodes::MissionMonitorNode::Status::Running);
  // Fresh: the discs overlap.
  m.on_fleet_position(other("/uav2", 2.1, 1.2), 0.23);
  m.tick(0.24);
  ASSERT_EQ(m.status(), nodes::MissionMonitorNode::Status::Done);
  const app::TrialVerdict& v = m.verdicts().at(0);
  EXPECT_TRUE(v.collided());
  EXPECT_TRUE(v.uav_contact);
  EXPECT_LT(v.min_separation, 0.0);
}

// Four UAVs' starts and targets in the door room's regions: placed one after the other, the
// first ones can leave no room for the last (one trial of `monte_carlo --uavs 4 --trials 500
// --seed 2` stopped the whole run so); the set is then drawn again. Every seed of a range gets
// its four pairs, each 2 uav_radius + hard_clearance apart.
TEST(FleetTrials, EverySeedPlacesFourUavsApartInTheDoorRoom) {
  const app::Scenario sc = door();
  const double spacing = 2 * sc.uav_radius + sc.hard_clearance;
  for (uint64_t seed = 0; seed < 3000; ++seed) {
    std::vector<app::TrialPlan> plans;
    ASSERT_NO_THROW(plans = app::fleet_trial_plans(sc, 4, seed, seed % 2 == 0)) << "seed " << seed;
    ASSERT_EQ(plans.size(), 4u);
    for (std::size_t a = 0; a < plans.size(); ++a)
      for (std::size_t b = a + 1; b < plans.size(); ++b) {
        ASSERT_GE((plans[a].start - plans[b].start).head<2>().norm(), spacing - 1e-12) << "seed " << seed;
        ASSERT_GE((plans[a].targets[0] - plans[b].targets[0]).norm(), spacing - 1e-12) << "seed " << seed;
      }
  }
}
