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
  g_.assign(n, 0.0);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
}

void AStarPlanner::push(double f, double h, int32_t node) {
  heap_.push_back({f, h, node});
  // Min-heap on f; ties broken towards lower h (closer to the target: fewer expansions).
  std::push_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return a.f > b.f || (a.f == b.f && a.h > b.h);
  });
}

AStarPlanner::HeapEntry AStarPlanner::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return a.f > b.f || (a.f == b.f && a.h > b.h);
  });
  const HeapEntry e = heap_.back();
  heap_.pop_back();
  return e;
}

double AStarPlanner::h(Cell c, Cell t, double chi) const {
  // h(x) = chi ((sqrt2 - 1) min|dx| + max|dx|)  (paper III-B)
  const double dx = std::abs(c.i - t.i), dy = std::abs(c.j - t.j);
  return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
}

bool AStarPlanner::closed(Cell c) const { return closed_[padded(c)] == gen_; }
bool AStarPlanner::opened(Cell c) const { return seen_[padded(c)] == gen_; }
double AStarPlanner::g(Cell c) const {
  return seen_[padded(c)] == gen_ ? g_[padded(c)] : std::numeric_limits<double>::infinity();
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
  if (++gen_ == 0) {  // stamp wrap-around: clear once every 2^32 queries
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    gen_ = 1;
  }
  heap_.clear();
  const int s = padded(start);
  const int t = padded(target);
  if (!free_[s]) return result;

  const double chi = options.chi;
  const int tx = target.i + 1, ty = target.j + 1;
  auto heuristic = [&](int k) {
    const double dx = std::abs(k % pw_ - tx), dy = std::abs(k / pw_ - ty);
    return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
  };
  // Neighbour offsets: 4 lateral, then 4 diagonal with their two lateral neighbours x11, x22.
  const int lat[4] = {1, -1, pw_, -pw_};
  const int diag[4][3] = {{1 + pw_, 1, pw_}, {1 - pw_, 1, -pw_}, {-1 + pw_, -1, pw_}, {-1 - pw_, -1, -pw_}};

  g_[s] = 0.0;
  parent_[s] = -1;
  seen_[s] = gen_;
  const double hs = heuristic(s);
  push(hs, hs, s);
  int best_h_node = s;
  double best_h = hs, best_h_g = 0.0;
  bool reached = false;

  while (!heap_.empty()) {
    const HeapEntry e = pop();
    const int x = e.node;
    if (closed_[x] == gen_) continue;  // stale entry (lazy deletion)
    closed_[x] = gen_;
    ++result.expansions;
    if (e.h < best_h || (e.h == best_h && g_[x] < best_h_g)) {
      best_h = e.h;
      best_h_g = g_[x];
      best_h_node = x;
    }
    if (x == t) {
      reached = true;
      break;
    }
    const double gx = g_[x];
    auto relax = [&](int y, double c) {
      const double gy = gx + c;
      if (seen_[y] != gen_ || gy < g_[y]) {
        seen_[y] = gen_;
        g_[y] = gy;
        parent_[y] = x;
        const double hy = heuristic(y);
        push(gy + hy, hy, y);
      }
    };
    for (int d : lat) {
      const int y = x + d;
      if (!free_[y] || closed_[y] == gen_) continue;
      relax(y, w_[y]);  // eq. (1), lateral: w(x)
    }
    for (const auto& d : diag) {
      const int y = x + d[0];
      if (!free_[y] || closed_[y] == gen_) continue;
      const int x11 = x + d[1], x22 = x + d[2];
      if (!options.allow_corner_cutting && (!free_[x11] || !free_[x22])) continue;
      const double wy = w_[y];
      const double side = 0.5 * (static_cast<double>(w_[x11]) + w_[x22]);
      relax(y, std::sqrt(wy * wy + side * side));  // eq. (1), diagonal
    }
  }

  const int end = reached ? t : best_h_node;
  result.status = reached ? PlanStatus::Reached : PlanStatus::TargetRedefined;
  result.target = unpadded(end);
  result.cost = g_[end];
  for (int k = end; k != -1; k = parent_[k]) result.cells.push_back(unpadded(k));
  std::reverse(result.cells.begin(), result.cells.end());
  result.points.reserve(result.cells.size());
  for (const Cell& c : result.cells) result.points.push_back(grid.point(c.i, c.j));
  for (size_t k = 1; k < result.points.size(); ++k) result.length_m += (result.points[k] - result.points[k - 1]).norm();
  return result;
}

}  // namespace bilateral::core
