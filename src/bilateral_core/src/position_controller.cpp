#include "bilateral_core/position_controller.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void PositionControllerParams::validate() const {
  require_positive("kp", kp);
  require_range("kd", kd, 0.0, 100.0);
  require_range("euler_angle_max", euler_angle_max, 0.01, 0.52);  // AR.Drone firmware allows up to 30 deg
  require_range("altitude", altitude, 0.1, 10.0);
  require_range("kz", kz, 0.0, 100.0);
  require_positive("vz_max", vz_max);
  require_range("k_yaw", k_yaw, 0.0, 100.0);
  require_positive("yaw_rate_max", yaw_rate_max);
  require_range("gust_accel", gust_accel, 0.0, 20.0);
  require_range("kp_max", kp_max, 0.0, 1000.0);
  require_positive("g", g);
}

std::pair<double, double> PositionControllerParams::gains_at(double margin) const {
  if (!(gust_accel > 0)) return {kp, kd};
  const double needed = margin > 0 ? gust_accel / (0.5 * margin) : kp_max;
  const double k = std::clamp(needed, kp, std::max(kp, kp_max));  // never below the base kp
  return {k, kd * std::sqrt(k / kp)};                             // the same damping ratio kd / (2 sqrt(kp))
}

PositionController::PositionController(PositionControllerParams p) : p_(p) { p_.validate(); }

TwistCommand PositionController::compute(const Vec2& x_sp, const UavState& s, double margin) const {
  // Desired horizontal acceleration: PD with the derivative on velocity (no kick when x_sp jumps).
  const auto [kp, kd] = p_.gains_at(margin);
  const Vec2 e = x_sp - s.position.head<2>();
  const Vec2 a = kp * e - kd * s.velocity.head<2>();
  // Into the body frame, then tilt: a = g tan(theta)  ->  fraction of euler_angle_max.
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  const double a_fwd = c * a.x() + sn * a.y();
  const double a_left = -sn * a.x() + c * a.y();
  TwistCommand cmd;
  cmd.linear_x = std::clamp(std::atan(a_fwd / p_.g) / p_.euler_angle_max, -1.0, 1.0);
  cmd.linear_y = std::clamp(std::atan(a_left / p_.g) / p_.euler_angle_max, -1.0, 1.0);
  cmd.linear_z = std::clamp(p_.kz * (p_.altitude - s.position.z()) / p_.vz_max, -1.0, 1.0);
  const double yaw_err = std::remainder(p_.yaw_ref - s.yaw, 2.0 * M_PI);
  cmd.angular_z = std::clamp(p_.k_yaw * yaw_err / p_.yaw_rate_max, -1.0, 1.0);
  return cmd;
}

}  // namespace bilateral::core
