// What a contact is, once, for the quadrotor model and the referee: the UAV's disc touches an
// obstacle when its centre is closer than uav_radius + kContactTolerance to it. The tolerance
// is numerical only (the model stops the disc where it meets the wall, d_obs = uav_radius, and
// floating point may put that a hair either side). first_contact() finds where a straight move
// first touches, so a physics step longer than a wall is thick cannot pass through it.
#pragma once
#include <optional>

#include "bilateral_core/geometry.hpp"
#include "bilateral_core/obstacle_map.hpp"

namespace bilateral::core {

inline constexpr double kContactTolerance = 1e-6;  // m

inline bool touches(double d_obs, double uav_radius) { return d_obs < uav_radius + kContactTolerance; }

/// The first point of the move from -> to at which a disc of uav_radius touches an obstacle of
/// the map, or nothing. Sphere tracing on the 1-Lipschitz d_obs of segment maps: each advance
/// is the clearance (at least 0.1 mm), so no contact deeper than 10 nm is stepped over; on
/// raster maps the advance is shortened by the resolution (their d_obs is per cell).
std::optional<Vec2> first_contact(const ObstacleMap& map, const Vec2& from, const Vec2& to, double uav_radius);

/// How far a disc of `radius` moves from `from` along the unit vector `dir` before it touches an
/// obstacle, looked for up to `up_to` metres (infinity when it does not touch within them).
double free_distance(const ObstacleMap& map, const Vec2& from, const Vec2& dir, double radius, double up_to);

}  // namespace bilateral::core
