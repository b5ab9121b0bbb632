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

void AStarPlanner::build_straight_jumps() {
  const int n = pw_ * ph_;
  const int step[4] = {1, -1, pw_, -pw_}, side[4] = {pw_, pw_, 1, 1};
  for (int d = 0; d < 4; ++d) {
    std::vector<int32_t>& jd = straight_jump_[d];
    jd.assign(static_cast<std::size_t>(n), 0);
    const int s = step[d], o = side[d];
    // A node m entered moving by s is a jump point when a free side node's predecessor column
    // (side node - s) is blocked: that side node is a forced neighbour.
    auto forced = [&](int m) { return (free_[m + o] && !free_[m - s + o]) || (free_[m - o] && !free_[m - s - o]); };
    // Sweep against the direction, so that node + s is done before node (the padded border is
    // blocked, so every ray ends inside the array).
    auto visit = [&](int k) {
      const int next = k + s;
      if (!free_[k] || !free_[next]) return;  // blocked, or blocked right after: 0
      if (forced(next))
        jd[k] = 1;
      else
        jd[k] = jd[next] > 0 ? jd[next] + 1 : jd[next] - 1;
    };
    if (s > 0) {
      for (int k = n - 1 - pw_; k >= pw_; --k) visit(k);
    } else {
      for (int k = pw_; k < n - pw_; ++k) visit(k);
    }
  }
}

int AStarPlanner::jump_straight(int x, int d, int to) const {
  const int jd = straight_jump_[d][x];
  // The target on the way: on the ray from x, no further than the jump point (or the last free
  // node). Checked first only when the target shares x's row (east, west) or column.
  const bool horizontal = d < 2;
  if (horizontal ? xy_[to].y == xy_[x].y : xy_[to].x == xy_[x].x) {
    const int delta = horizontal ? xy_[to].x - xy_[x].x : xy_[to].y - xy_[x].y;
    const int along = (d & 1) ? -delta : delta;
    if (along >= 1 && along <= (jd > 0 ? jd : -jd)) return to;
  }
  if (jd <= 0) return -1;
  return x + jd * (horizontal ? ((d & 1) ? -1 : 1) : ((d & 1) ? -pw_ : pw_));
}

int AStarPlanner::jump_diagonal(int n, int sx, int sy, int to) const {
  // sx = +-1 (x step), sy = +-pw_ (y step); n was entered diagonally without cutting a corner.
  const int dx = sx > 0 ? 0 : 1, dy = sy > 0 ? 2 : 3;
  for (;;) {
    if (!free_[n]) return -1;
    if (n == to) return n;
    if (jump_straight(n, dx, to) >= 0 || jump_straight(n, dy, to) >= 0) return n;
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
  ties_.clear();
  open.push(h(from), from);
  double fx = 0;  // f of the node being expanded: successors that tie with it skip the heap (as in A*)
  // A jump from x in direction (dx, dy) (each -1, 0 or 1): relax the jump point it finds.
  auto relax = [&](int x, double gx, int dx, int dy) {
    const int sx = dx, sy = dy * pw_;
    int y;
    if (dx != 0 && dy != 0) {
      if (!free_[x + sx] || !free_[x + sy]) return;  // no corner cutting
      y = jump_diagonal(x + sx + sy, sx, sy, to);
    } else {
      y = jump_straight(x, dx > 0 ? 0 : dx < 0 ? 1 : dy > 0 ? 2 : 3, to);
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
    const double fy = gy + h(y);
    if (fy <= fx + 1e-12 * fx) {
      ties_.emplace_back();
      ties_.back().f = fy;
      ties_.back().node = y;
    } else {
      open.push(fy, y);
    }
  };
  while (!ties_.empty() || !open.empty()) {
    int x;
    if (!ties_.empty()) {
      fx = ties_.back().f;
      x = ties_.back().node;
      ties_.pop_back();
    } else {
      const OpenEntry e = open.pop();
      fx = e.f;
      x = e.node;
    }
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
