// Conversions between the contract's messages and the core's types, and wall-clock stamps.
// nav_msgs/Odometry follows REP-105: pose in header.frame_id ("map"), twist in child_frame_id
// ("base_link"), so the velocity is rotated by the yaw both ways.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "bilateral_core/obstacle_map.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace bilateral::app {

/// Seconds on a monotonic clock: the injected time of the cores inside components.
double mono_now();
builtin_interfaces::msg::Time stamp_now();
/// The node classes' Stamper of the live system: wall-clock stamps (t, monotonic, is not a date).
inline builtin_interfaces::msg::Time wall_stamp(double /*t*/) { return stamp_now(); }
double stamp_seconds(const builtin_interfaces::msg::Time& t);
std_msgs::msg::Header header(const std::string& frame = "map");

core::UavState from_odometry(const nav_msgs::msg::Odometry& o);
nav_msgs::msg::Odometry to_odometry(const core::UavState& s, const builtin_interfaces::msg::Time& stamp);

geometry_msgs::msg::Point point(const core::Vec2& v, double z = 0.0);
core::Vec2 vec2(const geometry_msgs::msg::Point& p);

std::vector<core::Vec2> from_path(const nav_msgs::msg::Path& p);
nav_msgs::msg::Path to_path(const std::vector<core::Vec2>& points, double z);

geometry_msgs::msg::Twist to_twist(const core::TwistCommand& c);
core::TwistCommand from_twist(const geometry_msgs::msg::Twist& t);

/// The map as an occupancy grid at its planning resolution: 100 where d_obs is below half a
/// cell diagonal (an obstacle passes through the cell), 0 elsewhere.
nav_msgs::msg::OccupancyGrid to_occupancy_grid(const core::ObstacleMap& map);

bilateral_msgs::msg::Warning make_warning(uint8_t code, uint8_t severity, bool active, const core::Vec2& where,
                                          const std::string& source, const std::string& text);

}  // namespace bilateral::app
