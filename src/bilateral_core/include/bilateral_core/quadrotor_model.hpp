// AR.Drone-like quadrotor for simulation (replaces Gazebo + tum_simulator): commanded tilt
// followed with a first-order lag, horizontal acceleration from tilt, linear drag, a vertical
// speed loop, seeded coloured disturbances that grow near walls (the turbulence the thesis
// blames for overshoot, section 3.3.5), and a collision check of the UAV's radius.
// A contact is a crash: the moment the UAV's disc touches an obstacle (core::touches, the one
// definition the referee uses too) anywhere on a physics step's move, the model puts it at the
// first point of contact, stops it horizontally, turns the motors off and ignores every command
// until reset(); it then falls under gravity to the ground (a real quadrotor's propellers hit
// the wall; it does not bounce, fly on or hover).
// Deterministic for a given seed and time step.
#pragma once
#include <algorithm>
#include <cstdint>
#include <random>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/param_decl.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_core/safety_limits.hpp"

namespace bilateral::core {

// The model's parameters (uav_sim's table, under "model."; param_decl.hpp).
namespace quadrotor_decl {
inline constexpr ParamDecl euler_angle_max =
    real_param("euler_angle_max", 0.21, 0.01, 0.52, "rad", "tilt at |linear.x| = 1");
inline constexpr ParamDecl tau_tilt = positive_param("tau_tilt", 0.15, 10, "s", "attitude lag");
inline constexpr ParamDecl drag = real_param("drag", 0.35, 0, 10, "1/s", "linear drag");
inline constexpr ParamDecl vz_max = positive_param("vz_max", 0.7, 2, "m/s", "climb rate at linear.z = 1");
inline constexpr ParamDecl tau_vz = positive_param("tau_vz", 0.3, 10, "s", "climb lag");
inline constexpr ParamDecl yaw_rate_max =
    positive_param("yaw_rate_max", 1.75, 6.11, "rad/s", "yaw rate at angular.z = 1");
inline constexpr ParamDecl tau_yaw = positive_param("tau_yaw", 0.2, 10, "s", "yaw lag");
// The AR.Drone's own hover mode (all-zero cmd_vel): it brakes on its optical-flow velocity
// estimate, tilt = -atan(hover_gain * v / g) in the body frame.
inline constexpr ParamDecl hover_gain =
    real_param("hover_gain", 1.5, 0, 20, "1/s", "the drone's own velocity hold in hover mode");
// Disturbance: Ornstein-Uhlenbeck acceleration per axis, standard deviation sigma (m/s^2) scaled
// by intensity and by (1 + wall_gain * exp(-d_obs / wall_length)).
inline constexpr ParamDecl disturbance_sigma =
    real_param("disturbance_sigma", 0.04, 0, 10, "m/s^2", "disturbance standard deviation in open space");
inline constexpr ParamDecl disturbance_tau = positive_param("disturbance_tau", 0.4, 100, "s", "its correlation time");
inline constexpr ParamDecl disturbance_intensity =
    real_param("disturbance_intensity", 1.0, 0, 100, "", "its scale (the Monte Carlo sweep varies this)");
inline constexpr ParamDecl wall_gain =
    real_param("wall_gain", 2.0, 0, 100, "", "near a wall sigma grows to (1 + wall_gain) x ...");
inline constexpr ParamDecl wall_length =
    positive_param("wall_length", 0.4, 10, "m", "... decaying with exp(-d_obs / wall_length)");
}  // namespace quadrotor_decl

struct QuadrotorParams {
  double euler_angle_max = quadrotor_decl::euler_angle_max.default_value;
  double tau_tilt = quadrotor_decl::tau_tilt.default_value;
  double drag = quadrotor_decl::drag.default_value;
  double vz_max = quadrotor_decl::vz_max.default_value;
  double tau_vz = quadrotor_decl::tau_vz.default_value;
  double yaw_rate_max = quadrotor_decl::yaw_rate_max.default_value;
  double tau_yaw = quadrotor_decl::tau_yaw.default_value;
  double uav_radius = experiment_decl::uav_radius.default_value;
  double g = 9.81;
  double hover_gain = quadrotor_decl::hover_gain.default_value;
  double disturbance_sigma = quadrotor_decl::disturbance_sigma.default_value;
  double disturbance_tau = quadrotor_decl::disturbance_tau.default_value;
  double disturbance_intensity = quadrotor_decl::disturbance_intensity.default_value;
  double wall_gain = quadrotor_decl::wall_gain.default_value;
  double wall_length = quadrotor_decl::wall_length.default_value;
  void validate() const;
  /// The longest physics step the integration is valid for: half the shortest time constant
  /// (the lags are first-order, the disturbance an Ornstein-Uhlenbeck process; semi-implicit
  /// Euler follows them only well below their time constants).
  double max_step() const { return 0.5 * std::min({tau_tilt, tau_vz, tau_yaw, disturbance_tau}); }
};

class QuadrotorModel {
 public:
  QuadrotorModel(QuadrotorParams p, uint64_t seed);
  void reset(const Eigen::Vector3d& position, double yaw = 0.0);
  /// Advances by dt seconds under cmd; map (may be null) drives wall turbulence and collisions.
  void step(const TwistCommand& cmd, double dt, const ObstacleMap* map);

  const UavState& state() const { return s_; }
  double pitch() const { return pitch_; }
  double roll() const { return roll_; }
  /// Crash: the disc touched an obstacle on some step since reset(). The model then stays at
  /// the contact point in x, y, motors off, falling to z = 0.
  bool crashed() const { return crashed_; }
  bool collided() const { return crashed_; }
  int collision_count() const { return crashed_ ? 1 : 0; }  // a crash ends the flight: 0 or 1
  double impact_speed() const { return impact_speed_; }     // m/s, horizontal, just before contact
  const Vec2& impact_position() const { return impact_position_; }
  double min_clearance() const { return min_clearance_; }  // min d_obs(position) so far
  const QuadrotorParams& params() const { return p_; }

 private:
  void crash(const Vec2& contact, double speed);
  QuadrotorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  UavState s_;
  double pitch_ = 0.0, roll_ = 0.0;
  Vec2 disturbance_{0, 0};
  bool crashed_ = false;
  double impact_speed_ = 0.0;
  Vec2 impact_position_{0, 0};
  double min_clearance_ = std::numeric_limits<double>::infinity();
};

}  // namespace bilateral::core
