#include "bilateral_core/disc_connectivity.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include "bilateral_core/contact.hpp"

namespace bilateral::core {

DiscConnectivity::DiscConnectivity(const ObstacleMap& map, double clearance, double spacing, std::size_t max_nodes)
    : map_(map), c_(clearance), h_(spacing) {
  const Vec2 size = map.bounds().max - map.bounds().min;
  const double area = std::max(size.x() * size.y(), 1e-9);
  if (area / (h_ * h_) > static_cast<double>(max_nodes)) h_ = std::sqrt(area / static_cast<double>(max_nodes));
  // Offset by a third of a cell from the bounds: the lattice shares no line with a 5 cm grid.
  origin_ = map.bounds().min + Vec2(h_ / 3, h_ / 3);
  nx_ = std::max(1, static_cast<int>((size.x() - h_ / 3) / h_) + 1);
  ny_ = std::max(1, static_cast<int>((size.y() - h_ / 3) / h_) + 1);
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<float> clear(n);
  label_.assign(n, -1);
  auto at = [&](int i, int j) -> Vec2 { return origin_ + Vec2(i * h_, j * h_); };  // a Vec2, not an expression
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      clear[static_cast<std::size_t>(j) * nx_ + i] = static_cast<float>(map.d_obs(at(i, j)) - c_);
  // An edge is free when its whole length is: certainly when both ends have more clearance than
  // the edge is long (d_obs is 1-Lipschitz on segment maps), else checked exactly.
  const double slack = map.is_raster() ? map.resolution() : 0.0;
  auto edge_free = [&](int i, int j, int k, int l) {
    const float ca = clear[static_cast<std::size_t>(j) * nx_ + i], cb = clear[static_cast<std::size_t>(l) * nx_ + k];
    if (ca < kContactTolerance || cb < kContactTolerance) return false;
    const double len = h_ * std::hypot(k - i, l - j);
    if (std::min(ca, cb) > len + slack) return true;
    return !first_contact(map, at(i, j), at(k, l), c_).has_value();
  };
  const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::vector<int> stack;
  int next = 0;
  for (int j0 = 0; j0 < ny_; ++j0) {
    for (int i0 = 0; i0 < nx_; ++i0) {
      const std::size_t s0 = static_cast<std::size_t>(j0) * nx_ + i0;
      if (label_[s0] >= 0 || clear[s0] < kContactTolerance) continue;
      label_[s0] = next;
      stack.assign(1, static_cast<int>(s0));
      while (!stack.empty()) {
        const int s = stack.back();
        stack.pop_back();
        const int i = s % nx_, j = s / nx_;
        for (int d = 0; d < 8; ++d) {
          const int k = i + di[d], l = j + dj[d];
          if (k < 0 || l < 0 || k >= nx_ || l >= ny_) continue;
          const std::size_t t = static_cast<std::size_t>(l) * nx_ + k;
          if (label_[t] >= 0 || !edge_free(i, j, k, l)) continue;
          label_[t] = next;
          stack.push_back(static_cast<int>(t));
        }
      }
      ++next;
    }
  }
}

int DiscConnectivity::label_near(const Vec2& p) const {
  if (map_.d_obs(p) - c_ < kContactTolerance) return -1;
  const Vec2 q = (p - origin_) / h_;
  const int i0 = static_cast<int>(std::floor(q.x())), j0 = static_cast<int>(std::floor(q.y()));
  for (int j = j0 - 1; j <= j0 + 2; ++j) {
    for (int i = i0 - 1; i <= i0 + 2; ++i) {
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
      const int lab = label_[static_cast<std::size_t>(j) * nx_ + i];
      if (lab < 0) continue;
      if (!first_contact(map_, p, origin_ + Vec2(i * h_, j * h_), c_)) return lab;
    }
  }
  return -1;
}

bool DiscConnectivity::connected(const Vec2& a, const Vec2& b) const {
  if ((a - b).norm() < 1e-9) return map_.d_obs(a) - c_ >= kContactTolerance;
  if (!first_contact(map_, a, b, c_)) return true;  // in plain sight
  const int la = label_near(a), lb = label_near(b);
  return la >= 0 && la == lb;
}

std::shared_ptr<const DiscConnectivity> DiscConnectivity::shared(const ObstacleMap& map, double clearance,
                                                                 double spacing) {
  // Keyed by what the map is (its obstacles and bounds), not where it lives.
  std::ostringstream key;
  key.precision(17);
  key << clearance << ' ' << spacing << ' ' << map.bounds().min.transpose() << ' ' << map.bounds().max.transpose();
  if (map.is_raster()) {
    const Raster& r = *map.raster();
    key << " raster " << r.width << 'x' << r.height << ' ' << r.resolution << ' '
        << std::hash<std::string>{}(std::string(r.occupied.begin(), r.occupied.end()));
  } else {
    for (const auto& s : map.segments()) key << ' ' << s.a.transpose() << ' ' << s.b.transpose();
  }
  static std::mutex m;
  static std::map<std::string, std::shared_ptr<const DiscConnectivity>> cache;
  std::lock_guard<std::mutex> lock(m);
  auto& entry = cache[key.str()];
  if (!entry) entry = std::make_shared<const DiscConnectivity>(map, clearance, spacing);
  return entry;
}

}  // namespace bilateral::core
