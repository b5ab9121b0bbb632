#include "bilateral_core/astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {
namespace {
constexpr double kSqrt2m1 = 0.41421356237309504880;
}

void AStarOptions::validate() const {
  if (!(chi > 0.0 && chi <= 1.0)) throw ParameterError("chi", "must be in (0, 1] (an admissible factor)");
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached: return "reached";
    case PlanStatus::TargetRedefined: return "target_redefined";
    case PlanStatus::StartBlocked: return "start_blocked";
  }
  return "?";
}

namespace {
// Neighbour directions: 4 lateral, then 4 diagonal with the two lateral neighbours x11, x22
// that a diagonal step passes (eq. (1)).
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kInf = std::numeric_limits<double>::infinity();
template <class E>
bool heap_less(const E& a, const E& b) {
  return a.f > b.f || (a.f == b.f && a.h > b.h);
}
}  // namespace

AStarPlanner::AStarPlanner(const WeightGrid& weights) : weights_(weights) {
  const Grid& g = weights.grid();
  pw_ = g.nx + 2;
  ph_ = g.ny + 2;
  const size_t n = static_cast<size_t>(pw_) * ph_;
  w_.assign(n, 100.0f);
  free_.assign(n, 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int k = g.index(i, j);
      w_[padded({i, j})] = weights.w(k);
      free_[padded({i, j})] = weights.traversable(k) ? 1 : 0;
    }
  }
  lat_cost_.assign(n, kInf);
  diag_cost_.assign(4 * n, kInf);
  for (size_t k = 0; k < n; ++k) {
    if (free_[k]) lat_cost_[k] = w_[k];
  }
  for (int y = 1; y < ph_ - 1; ++y) {
    for (int x = 1; x < pw_ - 1; ++x) {
      const int k = y * pw_ + x;
      for (int d = 0; d < 4; ++d) {
        const int dx = kDx[4 + d], dy = kDy[4 + d];
        const int to = k + dx + dy * pw_, x11 = k + dx, x22 = k + dy * pw_;
        if (!free_[to] || !free_[x11] || !free_[x22]) continue;
        const double wy = w_[to], side = 0.5 * (static_cast<double>(w_[x11]) + w_[x22]);
        diag_cost_[4 * static_cast<size_t>(k) + d] = std::sqrt(wy * wy + side * side);
      }
    }
  }
  state_.assign(n, NodeState{0.0, -1, 0});

  // Connected components by breadth-first flood fill.
  component_.assign(n, -1);
  std::vector<int32_t> queue;
  queue.reserve(n);
  int32_t label = 0;
  const int lat[4] = {1, -1, pw_, -pw_};
  for (size_t k0 = 0; k0 < n; ++k0) {
    if (!free_[k0] || component_[k0] != -1) continue;
    component_begin_.push_back(static_cast<int32_t>(component_nodes_.size()));
    queue.clear();
    queue.push_back(static_cast<int32_t>(k0));
    component_[k0] = label;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int32_t k = queue[q];
      component_nodes_.push_back(k);
      for (int d : lat) {
        const int32_t y = k + d;
        if (free_[y] && component_[y] == -1) {
          component_[y] = label;
          queue.push_back(y);
        }
      }
    }
    ++label;
  }
  component_begin_.push_back(static_cast<int32_t>(component_nodes_.size()));
}

// A 4-ary min-heap: half the depth of a binary heap, and the four children of a node share a
// cache line (16-byte entries), which is what dominates A* on grids.
void AStarPlanner::push(double f, float h, int32_t node) {
  const HeapEntry e{f, h, node};
  std::size_t i = heap_.size();
  heap_.push_back(e);
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!heap_less(heap_[parent], e)) break;
    heap_[i] = heap_[parent];
    i = parent;
  }
  heap_[i] = e;
}

AStarPlanner::HeapEntry AStarPlanner::pop() {
  const HeapEntry top = heap_.front();
  const HeapEntry last = heap_.back();
  heap_.pop_back();
  const std::size_t n = heap_.size();
  if (n == 0) return top;
  std::size_t i = 0;
  while (true) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t end = std::min(first + 4, n);
    for (std::size_t c = first + 1; c < end; ++c) {
      if (heap_less(heap_[best], heap_[c])) best = c;
    }
    if (!heap_less(last, heap_[best])) break;
    heap_[i] = heap_[best];
    i = best;
  }
  heap_[i] = last;
  return top;
}

double AStarPlanner::h(Cell c, Cell t, double chi) const {
  // h(x) = chi ((sqrt2 - 1) min|dx| + max|dx|)  (paper III-B)
  const double dx = std::abs(c.i - t.i), dy = std::abs(c.j - t.j);
  return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
}

bool AStarPlanner::closed(Cell c) const { return state_[padded(c)].stamp == gen_ + 1; }
bool AStarPlanner::opened(Cell c) const { return state_[padded(c)].stamp >= gen_; }
double AStarPlanner::g(Cell c) const {
  const NodeState& s = state_[padded(c)];
  return s.stamp >= gen_ ? s.g : kInf;
}
PlanResult AStarPlanner::plan(const Vec2& start, const Vec2& target, const AStarOptions& options) {
  const Grid& grid = weights_.grid();
  const auto s = grid.nearest(start);
  const auto t = grid.nearest(target);
  Cell sc{s.first, s.second};
  // The UAV may hover closer to a wall than the blocked radius: start from the nearest
  // traversable node within 3 steps instead.
  if (!free_[padded(sc)]) {
    double best = std::numeric_limits<double>::infinity();
    Cell found = sc;
    for (int dj = -3; dj <= 3; ++dj) {
      for (int di = -3; di <= 3; ++di) {
        const Cell c{sc.i + di, sc.j + dj};
        if (c.i < 0 || c.j < 0 || c.i >= grid.nx || c.j >= grid.ny || !free_[padded(c)]) continue;
        const double d = (grid.point(c.i, c.j) - start).norm();
        if (d < best) {
          best = d;
          found = c;
        }
      }
    }
    sc = found;
  }
  return plan(sc, Cell{t.first, t.second}, options);
}

PlanResult AStarPlanner::plan(Cell start, Cell target, const AStarOptions& options) {
  options.validate();
  const Grid& grid = weights_.grid();
  if (start.i < 0 || start.j < 0 || start.i >= grid.nx || start.j >= grid.ny || target.i < 0 || target.j < 0 ||
      target.i >= grid.nx || target.j >= grid.ny) {
    throw ParameterError("start/target", "cell outside the grid");
  }
  PlanResult result;
  gen_ += 2;  // stamps: gen_ = opened, gen_ + 1 = closed; older values are stale
  if (gen_ < 2) {  // wrapped around after 2^31 queries: clear once
    for (auto& st : state_) st.stamp = 0;
    gen_ = 2;
  }
  heap_.clear();
  ties_.clear();
  const int s = padded(start);
  const int t = padded(target);
  if (!free_[s]) return result;

  const double chi = options.chi;
  int t_eff = t;
  if (!options.allow_corner_cutting && component_[t] != component_[s]) {
    // Unreachable (III-C): x_t := x_{h,min} over the start's component, then search for it.
    const int tx0 = target.i + 1, ty0 = target.j + 1;
    const int32_t c = component_[s];
    double best = kInf;
    for (int32_t q = component_begin_[c]; q < component_begin_[c + 1]; ++q) {
      const int32_t k = component_nodes_[q];
      const double dx = std::abs(k % pw_ - tx0), dy = std::abs(k / pw_ - ty0);
      const double hk = chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
      if (hk < best || (hk == best && k < t_eff)) {
        best = hk;
        t_eff = k;
      }
    }
  }
  const int tx = t_eff % pw_, ty = t_eff / pw_;
  auto heuristic = [&](int x, int y) {
    const double dx = std::abs(x - tx), dy = std::abs(y - ty);
    return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
  };
  const int offset[8] = {1, -1, pw_, -pw_, 1 + pw_, 1 - pw_, -1 + pw_, -1 - pw_};
  const uint32_t open_stamp = gen_, closed_stamp = gen_ + 1;

  state_[s] = {0.0, -1, open_stamp};
  const double hs = heuristic(s % pw_, s / pw_);
  push(hs, static_cast<float>(hs), s);
  int best_h_node = s;
  double best_h = hs, best_h_g = 0.0;
  bool reached = false;

  while (!ties_.empty() || !heap_.empty()) {
    HeapEntry e;
    if (!ties_.empty()) {
      e = ties_.back();
      ties_.pop_back();
    } else {
      e = pop();
    }
    const int x = e.node;
    NodeState& sx = state_[x];
    if (sx.stamp == closed_stamp) continue;  // stale entry (lazy deletion)
    sx.stamp = closed_stamp;
    ++result.expansions;
    const int xx = x % pw_, xy = x / pw_;
    const double hx = heuristic(xx, xy);
    if (hx < best_h || (hx == best_h && sx.g < best_h_g)) {
      best_h = hx;
      best_h_g = sx.g;
      best_h_node = x;
    }
    if (x == t_eff) {
      reached = true;
      break;
    }
    const double gx = sx.g;
    for (int d = 0; d < 8; ++d) {
      const int y = x + offset[d];
      double c;
      if (d < 4) {
        c = lat_cost_[y];  // eq. (1), lateral: w(x); +inf if blocked
      } else if (!options.allow_corner_cutting) {
        c = diag_cost_[4 * static_cast<size_t>(x) + (d - 4)];  // eq. (1), diagonal
      } else {
        if (!free_[y]) continue;
        const double wy = w_[y];
        const double side = 0.5 * (static_cast<double>(w_[x + kDx[d]]) + w_[x + kDy[d] * pw_]);
        c = std::sqrt(wy * wy + side * side);
      }
      if (c == kInf) continue;
      NodeState& sy = state_[y];
      const double gy = gx + c;
      if (sy.stamp < open_stamp) {
        sy = {gy, x, open_stamp};
      } else if (sy.stamp == open_stamp && gy < sy.g) {
        sy.g = gy;
        sy.parent = x;
      } else {
        continue;  // closed, or no better
      }
      const double hy = heuristic(xx + kDx[d], xy + kDy[d]);
      const double fy = gy + hy;
      // Equal up to rounding (g sums steps, h is computed directly): a relative 1e-12 slack
      // changes the order among ties only, never the cost beyond 1e-12 per step.
      if (fy <= e.f + 1e-12 * e.f) {
        ties_.push_back({fy, static_cast<float>(hy), y});
      } else {
        push(fy, static_cast<float>(hy), y);
      }
    }
  }

  // Searching for the real target can only fail with corner cutting (no component shortcut):
  // then x_{h,min} is the explored node of least h, as in the thesis.
  const int end = reached ? t_eff : best_h_node;
  result.status = (reached && t_eff == t) ? PlanStatus::Reached : PlanStatus::TargetRedefined;
  result.target = unpadded(end);
  result.cost = state_[end].g;
  for (int k = end; k != -1; k = state_[k].parent) result.cells.push_back(unpadded(k));
  std::reverse(result.cells.begin(), result.cells.end());
  result.points.reserve(result.cells.size());
  for (const Cell& c : result.cells) result.points.push_back(grid.point(c.i, c.j));
  for (size_t k = 1; k < result.points.size(); ++k) result.length_m += (result.points[k] - result.points[k - 1]).norm();
  return result;
}

}  // namespace bilateral::core
