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
#include <utility>

#include "bilateral_core/geometry.hpp"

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

struct PositionControllerParams {
  double kp = 2.0;                // 1/s^2: desired acceleration per metre of error
  double kd = 2.2;                // 1/s: damping per m/s of velocity
  double euler_angle_max = 0.21;  // rad, the drone's configured maximum tilt
  double altitude = 1.0;          // elevation setpoint, metres
  double kz = 1.0;                // 1/s
  double vz_max = 0.7;            // m/s at linear.z = 1
  double yaw_ref = 0.0;           // rad
  double k_yaw = 1.5;             // 1/s
  double yaw_rate_max = 1.75;     // rad/s at angular.z = 1
  // Clearance-aware stiffness: near an obstacle the gains stiffen so that a sustained gust of
  // gust_accel pushes the UAV at most half its contact margin (d_obs - uav_radius) off the
  // setpoint (the static offset of a PD loop is gust / kp), up to kp_max; kd keeps the damping
  // ratio of (kp, kd). gust_accel = 0: the fixed gains of the thesis's PD controller.
  double gust_accel = 0.0;  // m/s^2
  double kp_max = 8.0;      // 1/s^2
  double g = 9.81;
  void validate() const;
  /// The (kp, kd) used at this contact margin (metres; infinity: far from everything).
  std::pair<double, double> gains_at(double margin) const;
};

class PositionController {
 public:
  explicit PositionController(PositionControllerParams p);
  /// One control step: setpoint x_sp (map frame) and the UAV state -> command. margin: the
  /// UAV's contact margin, d_obs - uav_radius (metres), for the clearance-aware gains.
  TwistCommand compute(const Vec2& x_sp, const UavState& s,
                       double margin = std::numeric_limits<double>::infinity()) const;
  const PositionControllerParams& params() const { return p_; }

 private:
  PositionControllerParams p_;
};

}  // namespace bilateral::core
