// Jump point search (Harabor and Grastien, AAAI 2011) for AStarPlanner's flat case: one weight
// everywhere and no corner cutting, i.e. 8-connected octile costs where a diagonal step needs
// both lateral neighbours free (the rules of that variant, as in Harabor's later work and
// PathFinding.js's JPFMoveDiagonallyIfNoObstacles). Exact: among the optimal paths it keeps one
// that turns only at jump points, so the cost is A*'s (test_astar_optimality checks every query
// against Dijkstra and test_movingai against the benchmark's optimal lengths).
//
//  - Straight moves have forced neighbours: moving east, a free node above (below) whose
//    predecessor column above (below) is blocked can only be reached optimally through here, so
//    the node is a jump point.
//  - Diagonal moves have none under these rules; a diagonal jump stops where one of its two
//    straight sub-jumps finds a jump point, and at a diagonal step that would cut a corner.
//  - Successors of a node are only its natural and forced neighbours for the direction it was
//    entered in (all eight for the start).
// The open list, stamps and g/parent arrays are A*'s; a parent is the previous jump point, and
// plan() fills in the nodes between two jump points (a straight or diagonal run).
#include <cmath>
#include <cstdlib>

#include "bilateral_core/astar.hpp"

namespace bilateral::core {
namespace {
constexpr double kSqrt2m1 = 0.41421356237309504880;
// The eight directions: east, west, north, south, then the diagonals.
constexpr int kStepX[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kStepY[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

int AStarPlanner::jump_straight(int n, int step, int side, int to) const {
  // `step` moves along the run, `side` is the perpendicular offset (pw_ or 1).
  for (;;) {
    if (!free_[n]) return -1;
    if (n == to) return n;
    if ((free_[n + side] && !free_[n - step + side]) || (free_[n - side] && !free_[n - step - side])) return n;
    n += step;
  }
}

int AStarPlanner::jump_diagonal(int n, int sx, int sy, int to) const {
  // sx = +-1 (x step), sy = +-pw_ (y step); n was entered diagonally without cutting a corner.
  for (;;) {
    if (!free_[n]) return -1;
    if (n == to) return n;
    if (jump_straight(n + sx, sx, pw_, to) >= 0 || jump_straight(n + sy, sy, 1, to) >= 0) return n;
    if (!free_[n + sx] || !free_[n + sy]) return -1;  // the next diagonal step would cut a corner
    n += sx + sy;
  }
}

template <class Open>
bool AStarPlanner::jump_search(Open& open, int from, int to, const AStarOptions& options, std::size_t* expansions) {
  const double chi = options.chi;
  const int tx = xy_[to].x, ty = xy_[to].y;
  auto h = [&](int n) {
    const double dx = std::abs(xy_[n].x - tx), dy = std::abs(xy_[n].y - ty);
    return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
  };
  const uint32_t open_stamp = gen_, closed_stamp = gen_ + 1;
  state_[from] = {0.0, -1, open_stamp};
  open.clear();
  open.push(h(from), from);
  // A jump from x in direction (dx, dy) (each -1, 0 or 1): relax the jump point it finds.
  auto relax = [&](int x, double gx, int dx, int dy) {
    const int sx = dx, sy = dy * pw_;
    int y;
    if (dx != 0 && dy != 0) {
      if (!free_[x + sx] || !free_[x + sy]) return;  // no corner cutting
      y = jump_diagonal(x + sx + sy, sx, sy, to);
    } else {
      y = jump_straight(x + sx + sy, sx + sy, dx != 0 ? pw_ : 1, to);
    }
    if (y < 0) return;
    const int steps = std::max(std::abs(xy_[y].x - xy_[x].x), std::abs(xy_[y].y - xy_[x].y));
    const double gy = gx + steps * (dx != 0 && dy != 0 ? w0_diag_ : w0_lat_);
    NodeState& s = state_[y];
    if (s.stamp < open_stamp) {
      s = {gy, x, open_stamp};
    } else if (s.stamp == open_stamp && gy < s.g) {
      s.g = gy;
      s.parent = x;
    } else {
      return;
    }
    open.push(gy + h(y), y);
  };
  while (!open.empty()) {
    const OpenEntry e = open.pop();
    const int x = e.node;
    NodeState& sx = state_[x];
    if (sx.stamp == closed_stamp) continue;  // stale entry (lazy deletion)
    sx.stamp = closed_stamp;
    ++*expansions;
    if (x == to) return true;
    const double gx = sx.g;
    if (sx.parent < 0) {  // the start: every direction
      for (int d = 0; d < 8; ++d) relax(x, gx, kStepX[d], kStepY[d]);
      continue;
    }
    const int px = xy_[sx.parent].x, py = xy_[sx.parent].y;
    const int dx = (xy_[x].x > px) - (xy_[x].x < px), dy = (xy_[x].y > py) - (xy_[x].y < py);
    const int sxo = dx, syo = dy * pw_;
    if (dx != 0 && dy != 0) {  // diagonal: its two straight components and itself
      relax(x, gx, dx, 0);
      relax(x, gx, 0, dy);
      relax(x, gx, dx, dy);
    } else if (dx != 0) {  // horizontal: on, and the forced neighbours above and below
      relax(x, gx, dx, 0);
      for (const int side : {1, -1}) {
        if (free_[x + side * pw_] && !free_[x - sxo + side * pw_]) {
          relax(x, gx, 0, side);
          relax(x, gx, dx, side);
        }
      }
    } else {  // vertical
      relax(x, gx, 0, dy);
      for (const int side : {1, -1}) {
        if (free_[x + side] && !free_[x - syo + side]) {
          relax(x, gx, side, 0);
          relax(x, gx, side, dy);
        }
      }
    }
  }
  return false;
}

template bool AStarPlanner::jump_search<QuaternaryHeap>(QuaternaryHeap&, int, int, const AStarOptions&, std::size_t*);
template bool AStarPlanner::jump_search<RadixHeap>(RadixHeap&, int, int, const AStarOptions&, std::size_t*);

}  // namespace bilateral::core
