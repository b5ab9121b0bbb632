#include "bilateral_core/quadrotor_model.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_core/contact.hpp"
#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void QuadrotorParams::validate() const {
  namespace d = quadrotor_decl;
  for (const auto& [decl, value] : {std::pair{d::euler_angle_max, euler_angle_max},
                                    {d::tau_tilt, tau_tilt},
                                    {d::drag, drag},
                                    {d::vz_max, vz_max},
                                    {d::tau_vz, tau_vz},
                                    {d::yaw_rate_max, yaw_rate_max},
                                    {d::tau_yaw, tau_yaw},
                                    {experiment_decl::uav_radius, uav_radius},
                                    {d::disturbance_sigma, disturbance_sigma},
                                    {d::disturbance_tau, disturbance_tau},
                                    {d::disturbance_intensity, disturbance_intensity},
                                    {d::wall_gain, wall_gain},
                                    {d::wall_length, wall_length},
                                    {d::hover_gain, hover_gain}})
    require(decl, value);
}

QuadrotorModel::QuadrotorModel(QuadrotorParams p, uint64_t seed) : p_(p), rng_(seed) { p_.validate(); }

void QuadrotorModel::reset(const Eigen::Vector3d& position, double yaw) {
  s_ = UavState{};
  s_.position = position;
  s_.yaw = yaw;
  pitch_ = roll_ = 0.0;
  disturbance_.setZero();
  crashed_ = false;
  impact_speed_ = 0.0;
  impact_position_.setZero();
  min_clearance_ = std::numeric_limits<double>::infinity();
}

void QuadrotorModel::step(const TwistCommand& cmd, double dt, const ObstacleMap* map) {
  require_positive("dt", dt);
  if (crashed_) {  // motors off until reset(): it falls against the wall to the ground
    s_.velocity.z() -= p_.g * dt;
    s_.position.z() += s_.velocity.z() * dt;
    if (s_.position.z() <= 0.0) {
      s_.position.z() = 0.0;
      s_.velocity.z() = 0.0;
    }
    return;
  }
  const Vec2 before = s_.position.head<2>();
  if (map && touches(map->d_obs(before), p_.uav_radius)) {  // reset into contact (e.g. a start in a wall)
    min_clearance_ = std::min(min_clearance_, map->d_obs(before));
    crash(before, 0.0);
    return;
  }
  auto clamp1 = [](double v) { return std::clamp(std::isfinite(v) ? v : 0.0, -1.0, 1.0); };
  const double a_lag = dt / (p_.tau_tilt + dt);  // exact-enough discrete first-order lag
  double pitch_cmd = clamp1(cmd.linear_x) * p_.euler_angle_max;
  double roll_cmd = clamp1(cmd.linear_y) * p_.euler_angle_max;
  if (cmd.is_hover()) {
    const double c = std::cos(s_.yaw), sn = std::sin(s_.yaw);
    const double v_fwd = c * s_.velocity.x() + sn * s_.velocity.y();
    const double v_left = -sn * s_.velocity.x() + c * s_.velocity.y();
    pitch_cmd = std::clamp(std::atan(-p_.hover_gain * v_fwd / p_.g), -p_.euler_angle_max, p_.euler_angle_max);
    roll_cmd = std::clamp(std::atan(-p_.hover_gain * v_left / p_.g), -p_.euler_angle_max, p_.euler_angle_max);
  }
  pitch_ += (pitch_cmd - pitch_) * a_lag;
  roll_ += (roll_cmd - roll_) * a_lag;
  s_.yaw_rate += (clamp1(cmd.angular_z) * p_.yaw_rate_max - s_.yaw_rate) * (dt / (p_.tau_yaw + dt));
  s_.velocity.z() += (clamp1(cmd.linear_z) * p_.vz_max - s_.velocity.z()) * (dt / (p_.tau_vz + dt));

  const double d_obs = map ? map->d_obs(s_.position.head<2>()) : std::numeric_limits<double>::infinity();
  // Coloured disturbance, stronger near walls.
  const double sigma =
      p_.disturbance_sigma * p_.disturbance_intensity * (1.0 + p_.wall_gain * std::exp(-d_obs / p_.wall_length));
  if (sigma > 0) {
    const double k = std::sqrt(2.0 * dt / p_.disturbance_tau);
    disturbance_.x() += -disturbance_.x() * dt / p_.disturbance_tau + sigma * k * normal_(rng_);
    disturbance_.y() += -disturbance_.y() * dt / p_.disturbance_tau + sigma * k * normal_(rng_);
  } else {
    disturbance_.setZero();
  }
  const double c = std::cos(s_.yaw), sn = std::sin(s_.yaw);
  const double a_fwd = p_.g * std::tan(pitch_), a_left = p_.g * std::tan(roll_);
  const Vec2 a(c * a_fwd - sn * a_left, sn * a_fwd + c * a_left);
  Vec2 v = s_.velocity.head<2>();
  v += (a - p_.drag * v + disturbance_) * dt;  // semi-implicit Euler
  s_.velocity.head<2>() = v;
  s_.position += s_.velocity * dt;
  s_.position.z() = std::max(0.0, s_.position.z());
  s_.yaw = std::remainder(s_.yaw + s_.yaw_rate * dt, 2.0 * M_PI);

  if (map) {
    // The whole of this step's move is checked, not only where it ends: at a low physics rate
    // a step can be longer than a wall is thick.
    const Vec2 after = s_.position.head<2>();
    if (const auto contact = first_contact(*map, before, after, p_.uav_radius)) {
      min_clearance_ = std::min(min_clearance_, map->d_obs(*contact));
      crash(*contact, s_.velocity.head<2>().norm());
    } else {
      min_clearance_ = std::min(min_clearance_, map->d_obs(after));
    }
  }
}

void QuadrotorModel::crash(const Vec2& contact, double speed) {
  crashed_ = true;
  impact_speed_ = speed;
  impact_position_ = contact;
  s_.position.head<2>() = contact;
  s_.velocity.head<2>().setZero();  // stopped by the wall; it falls from here (step())
  s_.velocity.z() = 0.0;
  s_.yaw_rate = 0.0;
  pitch_ = roll_ = 0.0;
  disturbance_.setZero();
}

}  // namespace bilateral::core
