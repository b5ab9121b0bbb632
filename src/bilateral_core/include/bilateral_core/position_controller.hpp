// Position controller (paper IV): a PD law from position error to tilt and an elevation
// command, saturated, in the AR.Drone cmd_vel convention of ardrone_autonomy:
//   linear.x  = forward tilt (pitch) as a fraction of euler_angle_max, [-1, 1], + = fly forward
//   linear.y  = sideways tilt (roll) as a fraction of euler_angle_max, [-1, 1], + = fly left
//   linear.z  = vertical speed as a fraction of the maximum, [-1, 1], + = climb
//   angular.z = yaw rate as a fraction of the maximum, [-1, 1], + = counter-clockwise (left)
// Forward/left are the body axes: with yaw psi in the map frame (ENU), forward is
// (cos psi, sin psi) and left is (-sin psi, cos psi). All zeros is hover.
#pragma once
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <utility>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/param_decl.hpp"

namespace bilateral::core {

struct UavState {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Vector3d velocity{0, 0, 0};  // map frame
  double yaw = 0.0;                   // rad, from +x towards +y
  double yaw_rate = 0.0;
};

struct TwistCommand {
  double linear_x = 0, linear_y = 0, linear_z = 0, angular_z = 0;
  bool is_hover() const { return linear_x == 0 && linear_y == 0 && linear_z == 0 && angular_z == 0; }
};

// The controller's parameters (position_controller's table; param_decl.hpp).
namespace controller_decl {
inline constexpr ParamDecl kp = positive_param("kp", 2.0, 100, "1/s^2", "desired acceleration per metre of error");
inline constexpr ParamDecl kd = real_param("kd", 2.2, 0, 100, "1/s", "damping per m/s");
// The AR.Drone firmware allows up to 30 degrees.
inline constexpr ParamDecl euler_angle_max =
    real_param("euler_angle_max", 0.21, 0.01, 0.52, "rad", "must match the drone's configured maximum tilt");
inline constexpr ParamDecl altitude = real_param("altitude", 1.0, 0.1, 10, "m", "elevation setpoint");
inline constexpr ParamDecl kz = real_param("kz", 1.0, 0, 100, "1/s", "altitude gain");
inline constexpr ParamDecl vz_max = positive_param("vz_max", 0.7, 2, "m/s", "climb rate at linear.z = 1");
inline constexpr ParamDecl yaw_ref =
    real_param("yaw_ref", 0.0, -3.14159265358979323846, 3.14159265358979323846, "rad", "heading setpoint");
inline constexpr ParamDecl k_yaw = real_param("k_yaw", 1.5, 0, 100, "1/s", "heading gain");
inline constexpr ParamDecl yaw_rate_max =
    positive_param("yaw_rate_max", 1.75, 6.11, "rad/s", "yaw rate at angular.z = 1");
// Clearance-aware stiffness: near an obstacle the gains stiffen so that a sustained gust of
// gust_accel pushes the UAV at most half its contact margin (d_obs - uav_radius) off the setpoint
// (the static offset of a PD loop is gust / kp), up to kp_max; kd keeps the damping ratio of
// (kp, kd). gust_accel = 0: the fixed gains of the thesis's PD controller.
inline constexpr ParamDecl gust_accel =
    real_param("gust_accel", 1.0, 0, 20, "m/s^2",
               "clearance-aware gains: a sustained gust this strong pushes the UAV at most half its contact margin "
               "off the setpoint (0: fixed gains)");
inline constexpr ParamDecl kp_max =
    positive_param("kp_max", 8.0, 1000, "1/s^2", "the stiffest kp the clearance-aware gains use (never below kp)");
// Overshoot prevention (the thesis's future work): the speed along the direction of travel is
// held below the speed from which the UAV still stops before its disc of r_i would touch an
// obstacle ahead, braking at the tilt limit less a gust of gust_accel after stop_latency (see
// approach_speed_limit). Braking along the travel direction only: a push sideways would move the
// UAV off its path (towards the other post of a door).
inline constexpr FlagDecl approach_limit = {
    "approach_limit", true,
    "overshoot prevention: the speed is limited by the stopping distance to the obstacle ahead"};
inline constexpr ParamDecl stop_latency =
    real_param("stop_latency", 0.2, 0, 2, "s",
               "overshoot prevention: the time before braking takes hold (command period, link, attitude lag)");
}  // namespace controller_decl

/// The way ahead, for the overshoot prevention: `direction` the unit vector of travel, `free` how
/// far the UAV can move along it before its disc of r_i touches an obstacle (metres; infinity:
/// further than it needs to stop). Inside the r_i band already, `inside` is set and `toward` is
/// the unit vector to the nearest obstacle point: no speed and no acceleration towards it.
struct TravelAhead {
  Vec2 direction{0, 0};
  double free = std::numeric_limits<double>::infinity();
  bool inside = false;
  Vec2 toward{0, 0};
};

struct PositionControllerParams {
  double kp = controller_decl::kp.default_value;
  double kd = controller_decl::kd.default_value;
  double euler_angle_max = controller_decl::euler_angle_max.default_value;
  double altitude = controller_decl::altitude.default_value;
  double kz = controller_decl::kz.default_value;
  double vz_max = controller_decl::vz_max.default_value;
  double yaw_ref = controller_decl::yaw_ref.default_value;
  double k_yaw = controller_decl::k_yaw.default_value;
  double yaw_rate_max = controller_decl::yaw_rate_max.default_value;
  double gust_accel = controller_decl::gust_accel.default_value;
  double kp_max = controller_decl::kp_max.default_value;
  bool approach_limit = controller_decl::approach_limit.default_value;
  double stop_latency = controller_decl::stop_latency.default_value;
  double g = 9.81;
  void validate() const;
  /// The (kp, kd) used at this contact margin (metres; infinity: far from everything).
  std::pair<double, double> gains_at(double margin) const;
  /// The braking the overshoot prevention counts on: the tilt limit's acceleration less the
  /// worst modelled gust (gust_accel), never below a quarter of the tilt limit's.
  double braking_accel() const;
  /// How far the UAV moving at `speed` travels before it stands: speed * stop_latency +
  /// speed^2 / (2 braking_accel).
  double stopping_distance(double speed) const;
  /// The fastest speed from which the UAV still stops within `free` metres (the inverse of
  /// stopping_distance); 0 for free <= 0.
  double approach_speed_limit(double free) const;
};

/// The free way along the UAV's direction of travel for its disc of r_i (inside the r_i band
/// already: of the clearance it has now, less 2 cm (a raster map's cell), so flying along a wall is not read as
/// flying into it, and the direction to the nearest obstacle), looked for as far as the UAV
/// needs to stop. Nothing when the limit is off, or the UAV is still outside the r_i band.
std::optional<TravelAhead> travel_ahead(const ObstacleMap& map, const UavState& s, double r_i,
                                        const PositionControllerParams& p);

class PositionController {
 public:
  explicit PositionController(PositionControllerParams p);
  /// One control step: setpoint x_sp (map frame) and the UAV state -> command. margin: the
  /// UAV's contact margin, d_obs - uav_radius (metres), for the clearance-aware gains.
  /// ahead: the free way along the direction of travel, for the overshoot prevention (none: no
  /// limit).
  TwistCommand compute(const Vec2& x_sp, const UavState& s, double margin = std::numeric_limits<double>::infinity(),
                       const TravelAhead* ahead = nullptr) const;
  const PositionControllerParams& params() const { return p_; }

 private:
  PositionControllerParams p_;
};

}  // namespace bilateral::core
