#include "reference_jps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <queue>
#include <utility>

namespace bilateral::bench {
namespace {
constexpr double kSqrt2 = 1.41421356237309504880;
int sign(int v) { return (v > 0) - (v < 0); }
double octile(int di, int dj) {
  const int a = std::abs(di), b = std::abs(dj);
  return std::max(a, b) + (kSqrt2 - 1.0) * std::min(a, b);
}
using Entry = std::pair<double, int>;  // (f, node)
using Heap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
}  // namespace

ReferenceJps::ReferenceJps(int nx, int ny, std::vector<uint8_t> free)
    : nx_(nx),
      ny_(ny),
      free_(std::move(free)),
      g_(free_.size()),
      parent_(free_.size(), -1),
      seen_(free_.size(), 0),
      closed_(free_.size(), 0) {}

// Straight: stop at the goal, or at a node with a forced neighbour (a free side node whose
// predecessor on that side is blocked: without corner cutting it is reached optimally only
// through this node).
int ReferenceJps::jump_straight(int i, int j, int dx, int dy, int gi, int gj) const {
  for (;;) {
    i += dx;
    j += dy;
    if (!free_at(i, j)) return -1;
    if (i == gi && j == gj) return j * nx_ + i;
    if (dx != 0) {
      if ((free_at(i, j + 1) && !free_at(i - dx, j + 1)) || (free_at(i, j - 1) && !free_at(i - dx, j - 1)))
        return j * nx_ + i;
    } else {
      if ((free_at(i + 1, j) && !free_at(i + 1, j - dy)) || (free_at(i - 1, j) && !free_at(i - 1, j - dy)))
        return j * nx_ + i;
    }
  }
}

// Diagonal: no forced neighbours under the no-corner-cutting rule; stop at the goal or where one
// of the two straight scans from here finds a jump point.
int ReferenceJps::jump(int i, int j, int dx, int dy, int gi, int gj) const {
  if (dx == 0 || dy == 0) return jump_straight(i, j, dx, dy, gi, gj);
  for (;;) {
    if (!free_at(i + dx, j) || !free_at(i, j + dy) || !free_at(i + dx, j + dy)) return -1;
    i += dx;
    j += dy;
    if (i == gi && j == gj) return j * nx_ + i;
    if (jump_straight(i, j, dx, 0, gi, gj) >= 0 || jump_straight(i, j, 0, dy, gi, gj) >= 0) return j * nx_ + i;
  }
}

ReferenceJps::Result ReferenceJps::search(int s, int t) {
  Result result;
  if (s < 0 || t < 0 || s >= static_cast<int>(free_.size()) || t >= static_cast<int>(free_.size()) || !free_[s] ||
      !free_[t])
    return result;
  if (++generation_ == 0) {  // wrapped: clear once every 2^32 searches
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  const int gi = t % nx_, gj = t / nx_;
  Heap open;
  g_[s] = 0;
  parent_[s] = -1;
  seen_[s] = generation_;
  open.push({octile(s % nx_ - gi, s / nx_ - gj), s});
  while (!open.empty()) {
    const auto [f, node] = open.top();
    open.pop();
    if (closed_[node] == generation_) continue;  // a stale entry (lazy deletion)
    closed_[node] = generation_;
    ++result.expansions;
    if (node == t) {
      result.cost = g_[t];
      return result;
    }
    const int i = node % nx_, j = node / nx_;
    // The directions to search from here: all eight at the start; otherwise the natural and
    // forced neighbours of the direction this node was entered in.
    int dirs[8][2], nd = 0;
    auto add = [&](int dx, int dy) {
      dirs[nd][0] = dx;
      dirs[nd][1] = dy;
      ++nd;
    };
    if (parent_[node] < 0) {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx != 0 || dy != 0) add(dx, dy);
    } else {
      const int dx = sign(i - parent_[node] % nx_), dy = sign(j - parent_[node] / nx_);
      if (dx != 0 && dy != 0) {
        add(dx, 0);
        add(0, dy);
        add(dx, dy);
      } else if (dx != 0) {
        add(dx, 0);
        for (int side : {1, -1}) {
          if (free_at(i, j + side) && !free_at(i - dx, j + side)) {
            add(0, side);
            add(dx, side);
          }
        }
      } else {
        add(0, dy);
        for (int side : {1, -1}) {
          if (free_at(i + side, j) && !free_at(i + side, j - dy)) {
            add(side, 0);
            add(side, dy);
          }
        }
      }
    }
    for (int k = 0; k < nd; ++k) {
      const int next = jump(i, j, dirs[k][0], dirs[k][1], gi, gj);
      if (next < 0 || closed_[next] == generation_) continue;
      const int ni = next % nx_, nj = next / nx_;
      const double g = g_[node] + octile(ni - i, nj - j);  // a jump is a straight or diagonal run
      if (seen_[next] == generation_ && g >= g_[next]) continue;
      seen_[next] = generation_;
      g_[next] = g;
      parent_[next] = node;
      open.push({g + octile(ni - gi, nj - gj), next});
    }
  }
  return result;
}

}  // namespace bilateral::bench
