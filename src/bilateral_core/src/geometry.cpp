#include "bilateral_core/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace bilateral::core {

Vec2 closest_point(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

double distance(const Segment& s, const Vec2& p) { return (closest_point(s, p) - p).norm(); }

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
bool on_segment(const Segment& s, const Vec2& p) {
  return std::min(s.a.x(), s.b.x()) <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) &&
         std::min(s.a.y(), s.b.y()) <= p.y() && p.y() <= std::max(s.a.y(), s.b.y());
}
}  // namespace

bool intersects(const Segment& s, const Segment& t) {
  const double d1 = cross(t.b - t.a, s.a - t.a);
  const double d2 = cross(t.b - t.a, s.b - t.a);
  const double d3 = cross(s.b - s.a, t.a - s.a);
  const double d4 = cross(s.b - s.a, t.b - s.a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 == 0 && on_segment(t, s.a)) return true;
  if (d2 == 0 && on_segment(t, s.b)) return true;
  if (d3 == 0 && on_segment(s, t.a)) return true;
  if (d4 == 0 && on_segment(s, t.b)) return true;
  return false;
}

double distance(const Segment& s, const Segment& t) {
  if (intersects(s, t)) return 0.0;
  // Without an intersection the minimum is attained at an endpoint of one of them.
  return std::min(std::min(distance(s, t.a), distance(s, t.b)), std::min(distance(t, s.a), distance(t, s.b)));
}

}  // namespace bilateral::core
