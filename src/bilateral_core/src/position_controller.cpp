#include "bilateral_core/position_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "bilateral_core/contact.hpp"
#include "bilateral_core/errors.hpp"

namespace bilateral::core {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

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
                                    {d::kp_max, kp_max},
                                    {d::stop_latency, stop_latency}})
    require(decl, value);
  require_positive("g", g);
}

std::pair<double, double> PositionControllerParams::gains_at(double margin) const {
  if (!(gust_accel > 0)) return {kp, kd};
  const double needed = margin > 0 ? gust_accel / (0.5 * margin) : kp_max;
  const double k = std::clamp(needed, kp, std::max(kp, kp_max));  // never below the base kp
  return {k, kd * std::sqrt(k / kp)};                             // the same damping ratio kd / (2 sqrt(kp))
}

double PositionControllerParams::braking_accel() const {
  const double a_tilt = g * std::tan(euler_angle_max);
  return std::max(a_tilt - gust_accel, 0.25 * a_tilt);
}

double PositionControllerParams::stopping_distance(double speed) const {
  return speed * stop_latency + speed * speed / (2.0 * braking_accel());
}

double PositionControllerParams::approach_speed_limit(double free) const {
  if (!(free > 0)) return 0.0;
  if (!std::isfinite(free)) return std::numeric_limits<double>::infinity();
  // v tau + v^2 / (2 a) = free, solved for v >= 0.
  const double a = braking_accel(), tau = stop_latency;
  return a * (std::sqrt(tau * tau + 2.0 * free / a) - tau);
}

std::optional<TravelAhead> travel_ahead(const ObstacleMap& map, const UavState& s, double r_i,
                                        const PositionControllerParams& p) {
  if (!p.approach_limit) return std::nullopt;
  const Vec2 x = s.position.head<2>(), v = s.velocity.head<2>();
  const double speed = v.norm();
  const double d = map.d_obs(x);
  TravelAhead a;
  double radius = r_i;
  // How much less than the present clearance still counts as "along": 2 cm, or a raster map's
  // cell (its d_obs changes in whole cells).
  const double slack = std::max(0.02, map.is_raster() ? map.resolution() : 0.0);
  if (d < r_i) {
    const Vec2 q = map.nearest_obstacle_point(x);
    if ((q - x).norm() > 1e-9) {
      a.inside = true;
      a.toward = (q - x).normalized();
    }
    radius = d - slack;
  }
  if (speed < 1e-3) {
    if (!a.inside) return std::nullopt;
    return a;
  }
  a.direction = v / speed;
  a.free = radius > 0 ? free_distance(map, x, a.direction, radius, p.stopping_distance(speed) + 0.05) : 0.0;
  return a;
}

PositionController::PositionController(PositionControllerParams p) : p_(p) { p_.validate(); }

TwistCommand PositionController::compute(const Vec2& x_sp, const UavState& s, double margin,
                                         const TravelAhead* ahead) const {
  // Desired horizontal acceleration: PD with the derivative on velocity (no kick when x_sp jumps).
  const auto [kp, kd] = p_.gains_at(margin);
  const Vec2 e = x_sp - s.position.head<2>();
  Vec2 a = kp * e - kd * s.velocity.head<2>();
  if (ahead && p_.approach_limit) {
    // Overshoot prevention: along the direction of travel (u) the acceleration may only bring
    // the speed up to the stopping-distance limit, and brakes once it is above it, bringing it
    // back onto the limit within half the latency the limit allows for. Across the direction of
    // travel the PD law is untouched. Inside the r_i band, towards the nearest obstacle the
    // limit is 0: no approach, and no acceleration towards it.
    const double tau = std::max(0.5 * p_.stop_latency, 0.05);
    auto limit = [&](const Vec2& u, double v_max, double cap_max) {
      const double cap = std::min(cap_max, (v_max - s.velocity.head<2>().dot(u)) / tau);
      const double a_u = a.dot(u);
      if (a_u > cap) a += (cap - a_u) * u;
    };
    if (std::isfinite(ahead->free) && ahead->direction.squaredNorm() > 0)
      limit(ahead->direction, p_.approach_speed_limit(ahead->free), kInfinity);
    if (ahead->inside) limit(ahead->toward, 0.0, 0.0);
    // The tilt limit below clamps each body axis on its own, so a large sideways demand of the PD
    // law can clip part of the braking (flying diagonally). Kept so, measured: keeping the
    // braking at the expense of the sideways correction (or scaling the whole demand) brought the
    // UAV closer to the walls in Monte Carlo at intensity 4 (corridor: a crash, closest gap 0 m
    // instead of 0.05 m; corridor_1m 0.019-0.035 m instead of 0.049 m).
  }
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
