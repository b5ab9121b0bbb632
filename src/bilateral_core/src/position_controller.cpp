#include "bilateral_core/position_controller.hpp"

#include <algorithm>
#include <cmath>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void PositionControllerParams::validate() const {
  namespace d = controller_decl;
  for (const auto& [decl, value] : {std::pair{d::kp, kp},
                                    {d::kd, kd},
                                    {d::euler_angle_max, euler_angle_max},
                                    {d::altitude, altitude},
                                    {d::kz, kz},
                                    {d::vz_max, vz_max},
                                    {d::yaw_ref, yaw_ref},
                                    {d::k_yaw, k_yaw},
                                    {d::yaw_rate_max, yaw_rate_max},
                                    {d::gust_accel, gust_accel},
                                    {d::kp_max, kp_max}})
    require(decl, value);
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
