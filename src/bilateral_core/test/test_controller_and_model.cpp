// PD controller (signs, saturation, step response in closed loop with the model) and the
// quadrotor model (determinism, disturbance near walls, collisions).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bilateral_core/errors.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/contact.hpp"
#include "bilateral_core/quadrotor_model.hpp"

namespace core = bilateral::core;
using core::Vec2;

TEST(PositionController, SignsFollowTheArDroneConvention) {
  core::PositionController pc({});
  core::UavState s;
  s.position = {0, 0, 1};
  // Target ahead (+x, yaw 0): fly forward = positive linear.x, no sideways tilt.
  auto c = pc.compute(Vec2(0.5, 0), s);
  EXPECT_GT(c.linear_x, 0);
  EXPECT_NEAR(c.linear_y, 0, 1e-12);
  // Target to the left (+y): positive linear.y.
  c = pc.compute(Vec2(0, 0.5), s);
  EXPECT_GT(c.linear_y, 0);
  // Yawed by +90 deg: +y is forward now.
  s.yaw = M_PI / 2;
  c = pc.compute(Vec2(0, 0.5), s);
  EXPECT_GT(c.linear_x, 0);
  EXPECT_NEAR(c.linear_y, 0, 1e-12);
  // And the yaw loop turns it back (clockwise = negative angular.z).
  EXPECT_LT(c.angular_z, 0);
  // Below the altitude setpoint: climb.
  s.yaw = 0;
  s.position.z() = 0.5;
  EXPECT_GT(pc.compute(Vec2(0, 0), s).linear_z, 0);
  // Far targets saturate to [-1, 1].
  s.position.z() = 1;
  c = pc.compute(Vec2(100, -100), s);
  EXPECT_DOUBLE_EQ(c.linear_x, 1.0);
  EXPECT_DOUBLE_EQ(c.linear_y, -1.0);
}

TEST(PositionController, StepResponseSettlesWithBoundedOvershoot) {
  core::PositionController pc({});
  core::QuadrotorParams qp;
  qp.disturbance_sigma = 0;  // the nominal response
  core::QuadrotorModel m(qp, 1);
  m.reset({0, 0, 1});
  const double dt = 0.005;
  double max_x = 0, t_reach_90 = -1;
  for (int k = 0; k < static_cast<int>(10.0 / dt); ++k) {
    const auto cmd = pc.compute(Vec2(1.0, 0.0), m.state());  // a 1 m step
    m.step(cmd, dt, nullptr);
    max_x = std::max(max_x, m.state().position.x());
    if (t_reach_90 < 0 && m.state().position.x() >= 0.9) t_reach_90 = k * dt;
  }
  EXPECT_NEAR(m.state().position.x(), 1.0, 0.01) << "settles on the setpoint";
  EXPECT_NEAR(m.state().position.y(), 0.0, 1e-9);
  // Default gains (kp 2, kd 2.2, drag 0.35): about critically damped, so that overshoot comes
  // from disturbances and line-of-sight jumps, not from the controller itself.
  EXPECT_GT(t_reach_90, 1.0);
  EXPECT_LT(t_reach_90, 3.0);
  EXPECT_LT(max_x, 1.02) << "overshoot below 2 %";
}

TEST(QuadrotorModel, DeterministicForSeedAndTimeStep) {
  const auto map = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {5, 5}}, 0.1, true);
  auto run = [&](uint64_t seed) {
    core::QuadrotorModel m({}, seed);
    m.reset({2.5, 2.5, 1});
    core::TwistCommand cmd;
    for (int k = 0; k < 2000; ++k) m.step(cmd, 0.005, &map);
    return m.state().position;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(QuadrotorModel, DisturbanceGrowsNearWalls) {
  const auto map = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {20, 20}}, 0.1, true);
  auto spread = [&](Vec2 where) {
    double sum2 = 0;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
      core::QuadrotorModel m({}, seed);
      m.reset({where.x(), where.y(), 1});
      for (int k = 0; k < 200; ++k) m.step({}, 0.005, &map);  // 1 s free drift
      sum2 += (m.state().position.head<2>() - where).squaredNorm();
    }
    return std::sqrt(sum2 / 40);
  };
  const double centre = spread(Vec2(10, 10)), wall = spread(Vec2(10, 0.35));
  EXPECT_GT(wall, 1.5 * centre) << "turbulence near walls (thesis 3.3.5)";
}

TEST(QuadrotorModel, CollisionWhenCloserThanTheRadius) {
  const auto map = core::ObstacleMap::from_segments({}, core::Bounds{{0, 0}, {5, 5}}, 0.1, true);
  core::QuadrotorParams qp;
  qp.disturbance_sigma = 0;
  core::QuadrotorModel m(qp, 1);
  m.reset({2.5, 1.0, 1});
  core::TwistCommand back;
  back.linear_x = -1;  // fly backwards (-x) towards the wall at x = 0
  for (int k = 0; k < 2000 && !m.collided(); ++k) m.step(back, 0.005, &map);
  EXPECT_TRUE(m.collided());
  EXPECT_EQ(m.collision_count(), 1);
  EXPECT_LT(m.min_clearance(), 0.26 + core::kContactTolerance) << "stopped where the disc touches";
  EXPECT_GT(m.min_clearance(), 0.26 - 1e-6);
}

TEST(QuadrotorModel, AContactIsACrashTheUavStopsAtTheWallAndStaysThere) {
  // The thesis's door room; full tilt at the wall y = 3 from (1.0, 1.2): without crash physics
  // the model was at y = 3.9 after 2 s and y = 11.4 after 4 s (through the wall, out of the room).
  const auto map = core::ObstacleMap::from_segments({{{0.0, 3.0}, {2.15, 3.0}}, {{2.85, 3.0}, {5.0, 3.0}}},
                                                    core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
  core::QuadrotorParams qp;
  core::QuadrotorModel m(qp, 7);
  m.reset({1.0, 1.2, 1});
  core::TwistCommand at_wall;
  at_wall.linear_y = 1;  // for yaw 0 the body's left (+linear.y) is map +y
  double crash_t = -1;
  for (int k = 0; k < 800; ++k) {  // 4 s at 200 Hz
    m.step(at_wall, 0.005, &map);
    if (m.crashed() && crash_t < 0) crash_t = k * 0.005;
  }
  ASSERT_TRUE(m.crashed());
  EXPECT_GT(crash_t, 0.5);
  EXPECT_LT(crash_t, 3.0);
  EXPECT_NEAR(m.state().position.y(), 3.0 - qp.uav_radius, 1e-3) << "stopped where the disc touches the wall";
  EXPECT_NEAR(m.impact_position().y(), 3.0 - qp.uav_radius, 1e-3);
  EXPECT_GT(m.impact_speed(), 0.5) << "full tilt: it hits the wall fast";
  EXPECT_EQ(m.state().velocity.head<2>().norm(), 0.0);
  EXPECT_EQ(m.collision_count(), 1);
  const Eigen::Vector2d held = m.state().position.head<2>();
  core::TwistCommand away;
  away.linear_y = -1;
  away.linear_z = 1;
  for (int k = 0; k < 400; ++k) m.step(away, 0.005, &map);
  EXPECT_EQ(m.state().position.head<2>(), held) << "motors off: no command moves a crashed UAV";
  EXPECT_EQ(m.state().position.z(), 0.0) << "it fell from 1 m to the ground (0.45 s) under gravity";
  m.reset({1.0, 1.2, 1});
  EXPECT_FALSE(m.crashed()) << "until the trial is reset";
  m.step(away, 0.005, &map);
  EXPECT_FALSE(m.crashed());
}

TEST(QuadrotorModel, AStartInsideAWallIsACrashAtOnce) {
  const auto map =
      core::ObstacleMap::from_segments({{{0.0, 3.0}, {5.0, 3.0}}}, core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
  core::QuadrotorModel m(core::QuadrotorParams{}, 1);
  m.reset({2.5, 2.9, 1});  // 0.10 m from the wall: the 0.26 m disc overlaps it
  m.step({}, 0.005, &map);
  EXPECT_TRUE(m.crashed());
  EXPECT_EQ(m.state().position.y(), 2.9);
  EXPECT_EQ(m.impact_speed(), 0.0);
}

TEST(QuadrotorModel, ParametersAreValidatedByName) {
  core::QuadrotorParams p;
  p.tau_tilt = -1;
  try {
    core::QuadrotorModel m(p, 1);
    FAIL();
  } catch (const core::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "tau_tilt");
  }
}

// The whole move of a physics step is checked, not only where it ends: flown straight at a wall
// of no thickness from 241 starts, the model ends crashed on the near side at every step length
// from 5 ms to 0.5 s. Mutation checked: checking only the step's end point, 0.5 s steps fly
// through the wall uncrashed from 82 of the 241 starts (and every crash is placed inside it).
TEST(QuadrotorModel, NoPhysicsStepFliesThroughAWall) {
  const auto map =
      core::ObstacleMap::from_segments({{{-10.0, 3.0}, {20.0, 3.0}}}, core::Bounds{{-10, -10}, {20, 20}}, 0.05, false);
  core::QuadrotorParams qp;
  qp.disturbance_intensity = 0;
  core::TwistCommand at_wall;
  at_wall.linear_y = 1;
  for (double dt : {0.005, 0.02, 0.05, 0.1, 0.2, 0.5}) {
    int through = 0, uncrashed = 0;
    for (int k = 0; k <= 240; ++k) {
      core::QuadrotorModel m(qp, static_cast<uint64_t>(k));
      m.reset({0.01 * k, 3.0 - 0.27 - 0.0037 * k, 1});  // just outside the radius to 0.9 m away
      for (double t = 0; t < 8.0; t += dt) m.step(at_wall, dt, &map);
      if (!m.crashed()) ++uncrashed;
      if (m.state().position.y() > 3.0 - qp.uav_radius + 1e-6) ++through;
    }
    EXPECT_EQ(uncrashed, 0) << "dt " << dt;
    EXPECT_EQ(through, 0) << "dt " << dt << ": beyond the contact point";
  }
}

// A contact is the model's and the referee's one definition: within a micrometre of the radius.
TEST(Contact, ADiscTouchesWithinAMicrometreOfItsRadius) {
  EXPECT_TRUE(core::touches(0.26, 0.26));
  EXPECT_TRUE(core::touches(0.2600005, 0.26));
  EXPECT_FALSE(core::touches(0.260002, 0.26)) << "a near miss of 2 micrometres is no contact";
  const auto map =
      core::ObstacleMap::from_segments({{{0.0, 3.0}, {5.0, 3.0}}}, core::Bounds{{0, 0}, {5, 6}}, 0.05, false);
  const auto c = core::first_contact(map, {1, 1}, {1, 5}, 0.26);  // a move across the wall
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->y(), 3.0 - 0.26, 1e-6);
  EXPECT_FALSE(core::first_contact(map, {1, 1}, {4, 2.7}, 0.26).has_value()) << "0.3 m from the wall at most";
}

// Clearance-aware gains: far from obstacles the thesis's PD gains; within reach of a wall stiff
// enough that a sustained gust of gust_accel moves the UAV at most half its contact margin (the
// static offset gust / kp), capped at kp_max, with the damping ratio kept.
TEST(PositionController, GainsStiffenNearObstaclesSoAGustCannotPushTheUavIntoTheWall) {
  core::PositionControllerParams p;
  EXPECT_GT(p.gust_accel, 0.0) << "clearance-aware by default";
  p.gust_accel = 0;
  EXPECT_EQ(p.gains_at(0.05), std::make_pair(p.kp, p.kd)) << "gust_accel 0: fixed gains";
  p.gust_accel = 0.5;
  p.kp_max = 8;
  EXPECT_EQ(p.gains_at(std::numeric_limits<double>::infinity()), std::make_pair(p.kp, p.kd));
  EXPECT_EQ(p.gains_at(1.0), std::make_pair(p.kp, p.kd)) << "0.5 / 0.5 = 1 < kp: the base gains hold";
  const auto [kp, kd] = p.gains_at(0.2);  // 0.5 / 0.1 = 5
  EXPECT_DOUBLE_EQ(kp, 5.0);
  EXPECT_DOUBLE_EQ(kd / (2 * std::sqrt(kp)), p.kd / (2 * std::sqrt(p.kp))) << "the same damping ratio";
  EXPECT_LE(p.gust_accel / kp, 0.2 / 2 + 1e-12) << "the static offset is half the margin";
  EXPECT_DOUBLE_EQ(p.gains_at(0.05).first, 8.0) << "capped at kp_max";
  EXPECT_DOUBLE_EQ(p.gains_at(-0.01).first, 8.0) << "in contact: the stiffest";
  p.kp_max = 1.0;
  EXPECT_DOUBLE_EQ(p.gains_at(0.05).first, p.kp) << "a kp_max below kp never softens the base gains";
}

// Overshoot prevention (the thesis's future work): the speed along the direction of travel is
// limited by the stopping distance to the obstacle ahead. The formula's two directions agree,
// and the limit grows with the free way.
TEST(PositionController, TheApproachSpeedLimitIsTheSpeedThatStopsWithinTheFreeWay) {
  core::PositionControllerParams p;
  EXPECT_TRUE(p.approach_limit) << "on by default";
  EXPECT_NEAR(p.braking_accel(), 9.81 * std::tan(0.21) - 1.0, 1e-12) << "the tilt limit less the worst gust";
  for (double v : {0.05, 0.3, 0.6, 1.2}) EXPECT_NEAR(p.approach_speed_limit(p.stopping_distance(v)), v, 1e-12);
  EXPECT_EQ(p.approach_speed_limit(0.0), 0.0);
  EXPECT_EQ(p.approach_speed_limit(-0.1), 0.0) << "inside r_i: no approach at all";
  EXPECT_LT(p.approach_speed_limit(0.1), p.approach_speed_limit(0.3));
  p.gust_accel = 50;  // stronger than the tilt can hold: a quarter of the tilt's braking is kept
  EXPECT_NEAR(p.braking_accel(), 0.25 * 9.81 * std::tan(0.21), 1e-12);
}

// Flown at a wall with the setpoint inside it (the worst setpoint a fault could give: the PD law
// then accelerates at the wall at full tilt): with the overshoot prevention the UAV stops with
// its disc of r_i short of the wall, from every start distance; without it, it crashes. Flown
// along the same wall, the limit takes nothing from the speed. Mutations checked: braking at
// the rate of stop_latency instead of half of it ends 1.4 cm inside r_i; without the rule of no
// approach inside the r_i band the UAV creeps on into the wall (contact).
TEST(PositionController, OvershootPreventionStopsTheUavBeforeRiFlownAtAWall) {
  const double r_i = 0.31;
  const auto map =
      core::ObstacleMap::from_segments({{{-10.0, 3.0}, {20.0, 3.0}}}, core::Bounds{{-10, -10}, {20, 20}}, 0.05, false);
  core::QuadrotorParams qp;
  qp.disturbance_intensity = 0;
  for (const bool limit : {true, false}) {
    core::PositionControllerParams cp;
    cp.approach_limit = limit;
    core::PositionController pc(cp);
    int crashed = 0;
    // The further the start, the faster the UAV is when the wall comes within stopping distance
    // (2.5 m/s from 6 m away, at full tilt the whole way).
    for (const double y0 : {-3.0, -1.0, 0.0, 1.0, 2.0, 2.5}) {
      core::QuadrotorModel m(qp, 1);
      m.reset({0, y0, 1});
      double closest = 1e9;
      for (int k = 0; k < static_cast<int>(8.0 / 0.005) && !m.crashed(); ++k) {
        const auto ahead = core::travel_ahead(map, m.state(), r_i, pc.params());
        const double margin = map.d_obs(m.state().position.head<2>()) - qp.uav_radius;
        m.step(pc.compute(Vec2(0, 3.2), m.state(), margin, ahead ? &*ahead : nullptr), 0.005, &map);
        closest = std::min(closest, map.d_obs(m.state().position.head<2>()));
      }
      crashed += m.crashed();
      if (!limit) continue;
      // From 1 m and more: stopped at r_i (within 1 cm). From 0.5 m the UAV is already within
      // its stopping distance while its tilt builds up at full command (the lag carries 2 cm
      // more): still 3 cm from contact.
      EXPECT_GE(closest, r_i - (y0 <= 2.0 ? 0.01 : 0.02)) << "from y = " << y0;
    }
    if (limit) {
      EXPECT_EQ(crashed, 0);
    } else {
      EXPECT_EQ(crashed, 6) << "without the limit the PD law flies into the wall";
    }
  }
  // Along the wall at 0.4 m: the way ahead is free, so the speed is the PD law's.
  core::PositionController pc({});
  core::UavState s;
  s.position = {0, 2.6, 1};
  s.velocity = {0.8, 0, 0};
  const auto ahead = core::travel_ahead(map, s, r_i, pc.params());
  ASSERT_TRUE(ahead.has_value());
  EXPECT_TRUE(std::isinf(ahead->free));
  const auto with = pc.compute(Vec2(3, 2.6), s, 0.14, &*ahead), without = pc.compute(Vec2(3, 2.6), s, 0.14);
  EXPECT_DOUBLE_EQ(with.linear_x, without.linear_x);
  EXPECT_DOUBLE_EQ(with.linear_y, without.linear_y);
}
