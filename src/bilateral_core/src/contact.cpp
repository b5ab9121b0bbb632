#include "bilateral_core/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bilateral::core {

std::optional<Vec2> first_contact(const ObstacleMap& map, const Vec2& from, const Vec2& to, double uav_radius) {
  const Vec2 delta = to - from;
  const double length = delta.norm();
  const Vec2 dir = length > 0 ? Vec2(delta / length) : Vec2(0, 0);
  // Raster d_obs is constant over a cell: an advance must leave room for the cell's error, and
  // never shrink below a quarter cell (then it walks the cells one by one). On segment maps the
  // advance never shrinks below 0.1 mm, so a move grazing a wall still ends: what it can step
  // over is a contact under 0.1 mm long, which clips a wall's end by under 10 nm.
  const double slack = map.is_raster() ? map.resolution() : 0.0;
  const double min_advance = map.is_raster() ? map.resolution() / 4 : 1e-4;
  double s = 0, outside = 0;
  for (int k = 0; k < 100000; ++k) {
    const Vec2 p = from + s * dir;
    const double clearance = map.d_obs(p) - uav_radius;
    if (clearance < kContactTolerance) {
      if (s == outside) return p;
      // A minimum advance went past the boundary: bisect back to the first touching point.
      double out = outside, in = s;
      for (int b = 0; b < 40; ++b) {
        const double mid = 0.5 * (out + in);
        (map.d_obs(from + mid * dir) - uav_radius < kContactTolerance ? in : out) = mid;
      }
      return Vec2(from + in * dir);
    }
    if (s >= length) return std::nullopt;
    outside = s;
    s = std::min(length, s + std::max(clearance - slack, min_advance));
  }
  return std::nullopt;  // a grazing move of 100000 advances: it never came within the tolerance
}

double free_distance(const ObstacleMap& map, const Vec2& from, const Vec2& dir, double radius, double up_to) {
  const auto hit = first_contact(map, from, from + up_to * dir, radius);
  return hit ? (*hit - from).norm() : std::numeric_limits<double>::infinity();
}

}  // namespace bilateral::core
