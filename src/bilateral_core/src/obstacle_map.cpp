#include "bilateral_core/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// 1D squared Euclidean distance transform (Felzenszwalb & Huttenlocher 2012) of f into d.
void edt_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == kInf && f[v[k]] == kInf) continue;
    double s;
    while (true) {
      const int p = v[k];
      s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * q - 2.0 * p);
      if (s <= z[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = f[v[k]] == kInf ? kInf : dq * dq + f[v[k]];
  }
}

// Squared distance (in cells) from every cell centre to the nearest occupied cell centre.
std::vector<double> squared_edt(const Raster& r) {
  const int w = r.width, h = r.height;
  std::vector<double> g(static_cast<size_t>(w) * h);
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int i = 0; i < w; ++i) {  // columns
    f.resize(h);
    d.resize(h);
    for (int j = 0; j < h; ++j) f[j] = r.is_occupied(i, j) ? 0.0 : kInf;
    edt_1d(f, d, v, z);
    for (int j = 0; j < h; ++j) g[static_cast<size_t>(j) * w + i] = d[j];
  }
  for (int j = 0; j < h; ++j) {  // rows
    f.resize(w);
    d.resize(w);
    for (int i = 0; i < w; ++i) f[i] = g[static_cast<size_t>(j) * w + i];
    edt_1d(f, d, v, z);
    for (int i = 0; i < w; ++i) g[static_cast<size_t>(j) * w + i] = d[i];
  }
  return g;
}

// Distance from p to the axis-aligned box [lo, hi].
double box_distance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}
}  // namespace

ObstacleMap ObstacleMap::from_segments(std::vector<Segment> segments, Bounds bounds, double resolution,
                                       bool bounds_are_walls) {
  require_positive("resolution", resolution);
  if (!(bounds.max.x() > bounds.min.x() && bounds.max.y() > bounds.min.y())) {
    throw ParameterError("bounds", "max must be greater than min in x and y");
  }
  ObstacleMap m;
  m.segments_ = std::move(segments);
  if (bounds_are_walls) {
    const Vec2 a = bounds.min, c = bounds.max, b(c.x(), a.y()), d(a.x(), c.y());
    m.segments_.push_back({a, b});
    m.segments_.push_back({b, c});
    m.segments_.push_back({c, d});
    m.segments_.push_back({d, a});
  }
  m.bounds_ = bounds;
  m.resolution_ = resolution;
  return m;
}

ObstacleMap ObstacleMap::from_raster(Raster raster) {
  require_positive("resolution", raster.resolution);
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.occupied.size() != static_cast<size_t>(raster.width) * raster.height) {
    throw ParameterError("raster", "width x height must match the number of cells");
  }
  ObstacleMap m;
  const auto sq = squared_edt(raster);
  m.raster_dist_.resize(sq.size());
  for (size_t k = 0; k < sq.size(); ++k) {
    m.raster_dist_[k] = sq[k] == kInf ? std::numeric_limits<float>::infinity()
                                      : static_cast<float>(std::sqrt(sq[k]) * raster.resolution);
  }
  m.bounds_.min = raster.origin;
  m.bounds_.max = raster.origin + Vec2(raster.width, raster.height) * raster.resolution;
  m.resolution_ = raster.resolution;
  m.raster_ = std::move(raster);
  return m;
}

ObstacleMap ObstacleMap::with_discs(const std::vector<std::pair<Vec2, double>>& discs) const {
  if (raster_) {
    Raster r = *raster_;
    const double reach = 0.5 * std::sqrt(2.0) * r.resolution;  // a cell the disc enters, not only its centre
    for (const auto& [c, radius] : discs) {
      const int i0 = std::max(0, static_cast<int>(std::floor((c.x() - radius - r.origin.x()) / r.resolution)));
      const int i1 =
          std::min(r.width - 1, static_cast<int>(std::floor((c.x() + radius - r.origin.x()) / r.resolution)));
      const int j0 = std::max(0, static_cast<int>(std::floor((c.y() - radius - r.origin.y()) / r.resolution)));
      const int j1 =
          std::min(r.height - 1, static_cast<int>(std::floor((c.y() + radius - r.origin.y()) / r.resolution)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const Vec2 centre = r.origin + Vec2(i + 0.5, j + 0.5) * r.resolution;
          if ((centre - c).norm() <= radius + reach) r.occupied[static_cast<size_t>(j) * r.width + i] = 1;
        }
    }
    return from_raster(std::move(r));
  }
  std::vector<Segment> segs = segments_;
  constexpr double kPi = 3.14159265358979323846;
  for (const auto& [c, radius] : discs) {
    // The octagon's edges are tangent to the disc: its vertices at r / cos(pi / 8).
    const double rv = radius / std::cos(kPi / 8);
    Vec2 v[8];
    for (int k = 0; k < 8; ++k) v[k] = c + rv * Vec2(std::cos(k * kPi / 4 + kPi / 8), std::sin(k * kPi / 4 + kPi / 8));
    for (int k = 0; k < 8; ++k) segs.push_back({v[k], v[(k + 1) % 8]});
    for (int k = 0; k < 4; ++k) segs.push_back({v[k], v[k + 4]});
  }
  return from_segments(std::move(segs), bounds_, resolution_, false);
}

double ObstacleMap::d_obs(const Vec2& p) const {
  if (raster_) {
    const Raster& r = *raster_;
    if (!bounds_.contains(p)) return 0.0;
    const int i = std::min(r.width - 1, static_cast<int>((p.x() - r.origin.x()) / r.resolution));
    const int j = std::min(r.height - 1, static_cast<int>((p.y() - r.origin.y()) / r.resolution));
    if (r.is_occupied(i, j)) return 0.0;
    // Centre-to-centre distance minus half a cell: the distance to the occupied cell's edge,
    // to within res * (sqrt(2) - 1) / 2.
    return std::max(0.0, static_cast<double>(raster_dist_[static_cast<size_t>(j) * r.width + i]) - 0.5 * r.resolution);
  }
  // The least squared distance, one square root: the same value as the least of
  // distance(s, p) (the square root is monotonic and correctly rounded), the arithmetic of
  // closest_point inline (the door room's weight grid at 1 cm: 14.5 -> 11.8 ms).
  double best2 = kInf;
  for (const auto& s : segments_) {
    const Vec2 d = s.b - s.a;
    const double len2 = d.squaredNorm();
    // clamp(num / len2, 0, 1) without the division where it clamps (num <= 0 gives 0 and
    // num >= len2 gives 1 exactly, also after rounding).
    const double num = (p - s.a).dot(d);
    const double t = !(len2 > 0.0) || num <= 0.0 ? 0.0 : num >= len2 ? 1.0 : num / len2;
    const Vec2 c = s.a + t * d;
    best2 = std::min(best2, (c - p).squaredNorm());
  }
  return std::sqrt(best2);
}

void ObstacleMap::d_obs_row(double x0, double step, double y, int n, double* out) const {
  if (raster_ || segments_.empty()) {
    for (int i = 0; i < n; ++i) out[i] = d_obs(Vec2(x0 + i * step, y));
    return;
  }
  // The arithmetic of d_obs(p), operation for operation, with the segments outside: the least
  // squared distance per point, then one square root (min does not depend on the order). In
  // chunks of 64 points, the segments nearest the chunk's span first; a segment whose bounding
  // box is farther from the span than every point's least distance so far cannot be any point's
  // nearest and is skipped, with it every farther one (the margin covers the rounding of the
  // squared distances, which is far below it): 2-3x fewer segment distances in a room.
  constexpr int kChunk = 64;
  std::vector<std::pair<double, std::size_t>> order;  // per call: maps are shared across threads
  order.reserve(segments_.size());
  for (int c0 = 0; c0 < n; c0 += kChunk) {
    const int c1 = std::min(n, c0 + kChunk);
    const double xa = std::min(x0 + c0 * step, x0 + (c1 - 1) * step);
    const double xb = std::max(x0 + c0 * step, x0 + (c1 - 1) * step);
    order.clear();
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const Segment& s = segments_[k];
      const double gx = std::max({0.0, std::min(s.a.x(), s.b.x()) - xb, xa - std::max(s.a.x(), s.b.x())});
      const double gy = std::max({0.0, std::min(s.a.y(), s.b.y()) - y, y - std::max(s.a.y(), s.b.y())});
      order.emplace_back(gx * gx + gy * gy, k);
    }
    std::sort(order.begin(), order.end());
    for (int i = c0; i < c1; ++i) out[i] = kInf;
    double chunk_max = kInf;
    for (const auto& [gap2, k] : order) {
      if (gap2 > chunk_max * (1.0 + 1e-6) + 1e-12) break;
      const Segment& s = segments_[k];
      const double ax = s.a.x(), ay = s.a.y(), dx = s.b.x() - ax, dy = s.b.y() - ay;
      const double len2 = dx * dx + dy * dy;
      const bool point = !(len2 > 0.0);
      const double ry = y - ay;
      chunk_max = 0.0;
      for (int i = c0; i < c1; ++i) {
        const double px = x0 + i * step;
        const double num = (px - ax) * dx + ry * dy;
        const double q = num / len2;  // used only where it does not clamp, as in d_obs(p)
        const double t = point || num <= 0.0 ? 0.0 : num >= len2 ? 1.0 : q;
        const double ex = (ax + t * dx) - px, ey = (ay + t * dy) - y;
        out[i] = std::min(out[i], ex * ex + ey * ey);
        chunk_max = std::max(chunk_max, out[i]);
      }
    }
    for (int i = c0; i < c1; ++i) out[i] = std::sqrt(out[i]);
  }
}

double ObstacleMap::d_obs(const Vec2& p, const Vec2& q) const {
  if (raster_) {
    // Sample at a quarter cell: conservative to within that step.
    const double len = (q - p).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * raster_->resolution))));
    double best = kInf;
    for (int k = 0; k <= n; ++k) best = std::min(best, d_obs(p + (q - p) * (static_cast<double>(k) / n)));
    return best;
  }
  const Segment path{p, q};
  double best = kInf;
  for (const auto& s : segments_) best = std::min(best, distance(s, path));
  return best;
}

std::pair<Vec2, int> ObstacleMap::nearest_obstacle(const Vec2& p, int skip) const {
  if (raster_) {
    const Raster& r = *raster_;
    // Search a window that surely contains the nearest occupied cell.
    const double reach = std::min(d_obs(p) + 2.0 * r.resolution, 5.0);
    const int ci = static_cast<int>(std::floor((p.x() - r.origin.x()) / r.resolution));
    const int cj = static_cast<int>(std::floor((p.y() - r.origin.y()) / r.resolution));
    const int rad = static_cast<int>(std::ceil(reach / r.resolution)) + 1;
    double best = kInf;
    Vec2 best_p = p;
    for (int j = std::max(0, cj - rad); j <= std::min(r.height - 1, cj + rad); ++j) {
      for (int i = std::max(0, ci - rad); i <= std::min(r.width - 1, ci + rad); ++i) {
        if (!r.is_occupied(i, j)) continue;
        const Vec2 lo = r.origin + Vec2(i, j) * r.resolution;
        const Vec2 hi = lo + Vec2(r.resolution, r.resolution);
        const double dist = box_distance(p, lo, hi);
        if (dist < best) {
          best = dist;
          best_p = Vec2(std::clamp(p.x(), lo.x(), hi.x()), std::clamp(p.y(), lo.y(), hi.y()));
        }
      }
    }
    return {best_p, -1};
  }
  double best = kInf;
  int best_i = -1;
  Vec2 best_p = p;
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    if (i == skip) continue;
    const Vec2 c = closest_point(segments_[i], p);
    const double dist = (c - p).norm();
    if (dist < best) {
      best = dist;
      best_i = i;
      best_p = c;
    }
  }
  return {best_p, best_i};
}

Vec2 ObstacleMap::nearest_obstacle_point(const Vec2& p) const { return nearest_obstacle(p).first; }

}  // namespace bilateral::core
