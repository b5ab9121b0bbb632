// 2D geometry in the map frame (ENU, metres): points, segments and exact distances.
#pragma once
#include <Eigen/Core>

namespace bilateral::core {

using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 a;
  Vec2 b;
};

/// Closest point of segment s to p.
Vec2 closest_point(const Segment& s, const Vec2& p);
/// Euclidean distance from p to segment s.
double distance(const Segment& s, const Vec2& p);
/// True when the two segments intersect (touching counts).
bool intersects(const Segment& s, const Segment& t);
/// Minimum Euclidean distance between two segments (0 when they intersect).
double distance(const Segment& s, const Segment& t);

}  // namespace bilateral::core
