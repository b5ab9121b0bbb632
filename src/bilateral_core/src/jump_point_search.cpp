// Jump point search (Harabor and Grastien, AAAI 2011) without corner cutting: 8-connected
// octile costs where a diagonal step needs both lateral neighbours free (the rules of that
// variant, as in Harabor's later work and PathFinding.js's JPFMoveDiagonallyIfNoObstacles),
// extended to weighted grids in the spirit of JPSW (Carlson et al., AAAI 2023): jumps cross the
// nodes of the grid's least weight w0 (eq. (2): weight 1, the room beyond r_o), A* steps with
// eq. (1) costs everywhere else. Exact: among the optimal paths it keeps one that turns only at
// jump points, so the cost is A*'s (test_astar_optimality checks every query against Dijkstra,
// on uniform, banded and walled grids, and test_movingai against the benchmark's optimal lengths).
//
//  - A node is plain when it and its eight neighbours are blocked or of weight w0: there eq. (1)
//    costs are w0 and sqrt 2 w0 and every pruning argument of the flat case holds (they compare
//    paths inside the node's 3 x 3 neighbourhood). A node of weight w0 next to a heavier one, and
//    every heavier node, is expanded as A* does (all eight neighbours, eq. (1) costs); a jump
//    ends where it enters such a node (it is a jump point). Why exact: an optimal path's runs
//    across plain nodes start and end at such nodes (or the start and target), each run an
//    optimal path of the grid in which only the plain nodes are free, which jump point search
//    finds; the nodes where runs meet are expanded fully, a superset of the pruned successors.
//  - Straight moves have forced neighbours: moving east, a free node above (below) whose
//    predecessor column above (below) is blocked can only be reached optimally through here, so
//    the node is a jump point.
//  - Diagonal moves have none under these rules; a diagonal jump stops where one of its two
//    straight sub-jumps finds a jump point, and at a diagonal step that would cut a corner.
//  - Successors of a plain node are only its natural and forced neighbours for the direction it
//    was entered in (all eight for the start and for the nodes expanded as A* does).
// The open list, stamps and g/parent arrays are A*'s, h is the search's (the octile distance and
// the weight premiums); a parent is the previous jump point, and plan() fills in the nodes
// between two jump points (a straight or diagonal run).
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "bilateral_core/astar.hpp"

namespace bilateral::core {
namespace {
// The eight directions: east, west, north, south, then the diagonals.
constexpr int kStepX[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kStepY[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

bool AStarPlanner::has_forced_neighbour(int m, int s, int o) const {
  return (free_[m + o] && !free_[m - s + o]) || (free_[m - o] && !free_[m - s - o]);
}

uint8_t AStarPlanner::plain_class(int k) const {
  if (!free_[k] || w_[k] != w0_) return 0;
  const int around[8] = {1, -1, pw_, -pw_, 1 + pw_, 1 - pw_, -1 + pw_, -1 - pw_};
  for (const int o : around)
    if (free_[k + o] && w_[k + o] != w0_) return 2;
  return 1;
}

void AStarPlanner::classify_plain() {
  const int n = pw_ * ph_;
  plain_.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) plain_[k] = free_[k] && w_[k] == w0_ ? 1 : 0;
  if (uniform_) return;
  // Every heavier traversable node makes its plain neighbours ends of jumps (plain_class, for
  // the whole grid at once; the padded border is blocked: the interior's neighbours exist).
  const int around[8] = {1, -1, pw_, -pw_, 1 + pw_, 1 - pw_, -1 + pw_, -1 - pw_};
  for (int k = pw_; k < n - pw_; ++k) {
    if (!free_[k] || plain_[k]) continue;
    for (const int o : around)
      if (plain_[k + o]) plain_[k + o] = 2;
  }
}

void AStarPlanner::build_straight_jumps() {
  const int n = pw_ * ph_;
  jump_tables_ = true;
  const int step[4] = {1, -1, pw_, -pw_}, side[4] = {pw_, pw_, 1, 1};
  for (int d = 0; d < 4; ++d) {
    NodeVector<int32_t>& jd = straight_jump_[d];
    jd.resize(static_cast<std::size_t>(n));
    const int s = step[d], o = side[d];
    // A node m entered moving by s is a jump point when a free side node's predecessor column
    // (side node - s) is blocked: that side node is a forced neighbour. Around a plain node the
    // free nodes are plain.
    auto forced = [&](int m) { return has_forced_neighbour(m, s, o); };
    // Sweep against the direction, so that node + s is done before node (the padded border is
    // blocked, so every ray ends inside the array). Only plain nodes have entries (jumps start
    // there); a node next to a heavier one ends the jump that enters it.
    auto visit = [&](int k) {
      const int next = k + s;
      if (plain_[k] != 1 || !plain_[next])  // not plain, or blocked right after
        jd[k] = 0;
      else if (plain_[next] == 2 || forced(next))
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
  if (!jump_tables_) return jump_straight_bits(x, d, to);
  const int jd = straight_jump_[d][x];
  // The target on the way: on the ray from x, no further than the jump point (or the last free
  // node). Checked first only when the target shares x's row (east, west) or column.
  const bool horizontal = d < 2;
  if (horizontal ? xy(to).y == xy(x).y : xy(to).x == xy(x).x) {
    const int delta = horizontal ? xy(to).x - xy(x).x : xy(to).y - xy(x).y;
    const int along = (d & 1) ? -delta : delta;
    if (along >= 1 && along <= (jd > 0 ? jd : -jd)) return to;
  }
  if (jd <= 0) return -1;
  return x + jd * (horizontal ? ((d & 1) ? -1 : 1) : ((d & 1) ? -pw_ : pw_));
}

namespace {
// Bits c .. c + 63 of a line of bits (bit i of word i / 64 is node i of the line); zero below
// bit 0. Every line has one zero word more than it needs, so c + 63 may pass its end.
inline uint64_t bits64(const uint64_t* line, int c) {
  if (c < 0) return c > -64 ? line[0] << -c : 0;
  const int w = c >> 6, b = c & 63;
  return b == 0 ? line[w] : (line[w] >> b) | (line[w + 1] << (64 - b));
}

// Block-based straight jumps (Harabor and Grastien, ICAPS 2014, "Improving jump point
// search"), 64 nodes a step: along a line (a row, or a column in the transposed bits) from
// position c moving forward (+1) or back (-1), the first position where the jump stops: a node
// that is not plain (blocked, or next to a heavier node), a node with a forced neighbour (a free
// node on a neighbouring line whose predecessor there is blocked), or the target's position t
// (-1: not on this line). Returns that position; the caller tells blocked from the rest.
inline int scan_line(const uint64_t* plain, const uint64_t* side_a, const uint64_t* side_b, int c, int dir, int t) {
  if (dir > 0) {
    for (int at = c + 1;; at += 64) {
      uint64_t stop = ~bits64(plain, at);
      stop |= bits64(side_a, at) & ~bits64(side_a, at - 1);
      stop |= bits64(side_b, at) & ~bits64(side_b, at - 1);
      if (t >= at && t < at + 64) stop |= uint64_t{1} << (t - at);
      if (stop) return at + __builtin_ctzll(stop);
    }
  }
  for (int at = c - 1;; at -= 64) {  // bits at - 63 .. at, the highest set one first
    const int lo = at - 63;
    uint64_t stop = ~bits64(plain, lo);
    stop |= bits64(side_a, lo) & ~bits64(side_a, lo + 1);
    stop |= bits64(side_b, lo) & ~bits64(side_b, lo + 1);
    if (t >= lo && t <= at) stop |= uint64_t{1} << (t - lo);
    if (stop) return lo + 63 - __builtin_clzll(stop);
  }
}
}  // namespace

void AStarPlanner::build_jump_bits() {
  row_words_ = (pw_ + 63) / 64 + 1;
  col_words_ = (ph_ + 63) / 64 + 1;
  row_free_bits_.assign(static_cast<std::size_t>(row_words_) * ph_, 0);
  row_plain_bits_.assign(row_free_bits_.size(), 0);
  col_free_bits_.assign(static_cast<std::size_t>(col_words_) * pw_, 0);
  col_plain_bits_.assign(col_free_bits_.size(), 0);
  for (int y = 0; y < ph_; ++y) {
    const uint8_t* const f = free_.data() + static_cast<std::size_t>(y) * pw_;
    const uint8_t* const p = plain_.data() + static_cast<std::size_t>(y) * pw_;
    uint64_t* const rf = row_free_bits_.data() + static_cast<std::size_t>(y) * row_words_;
    uint64_t* const rp = row_plain_bits_.data() + static_cast<std::size_t>(y) * row_words_;
    const uint64_t ybit = uint64_t{1} << (y & 63);
    const std::size_t yword = static_cast<std::size_t>(y >> 6);
    for (int x = 0; x < pw_; ++x) {
      const uint64_t on = f[x] != 0, plain = p[x] == 1;
      rf[x >> 6] |= on << (x & 63);
      rp[x >> 6] |= plain << (x & 63);
      const std::size_t cw = static_cast<std::size_t>(x) * col_words_ + yword;
      col_free_bits_[cw] |= on ? ybit : 0;
      col_plain_bits_[cw] |= plain ? ybit : 0;
    }
  }
}

void AStarPlanner::set_jump_bits(int k, int x, int y) {
  auto put = [](std::vector<uint64_t>& bits, std::size_t word, int bit, bool on) {
    const uint64_t m = uint64_t{1} << bit;
    bits[word] = on ? (bits[word] | m) : (bits[word] & ~m);
  };
  const std::size_t rw = static_cast<std::size_t>(y) * row_words_ + (x >> 6);
  const std::size_t cw = static_cast<std::size_t>(x) * col_words_ + (y >> 6);
  put(row_free_bits_, rw, x & 63, free_[k] != 0);
  put(row_plain_bits_, rw, x & 63, plain_[k] == 1);
  put(col_free_bits_, cw, y & 63, free_[k] != 0);
  put(col_plain_bits_, cw, y & 63, plain_[k] == 1);
}

int AStarPlanner::jump_straight_bits(int x, int d, int to) const {
  const int cx = xy(x).x, cy = xy(x).y, dir = (d & 1) ? -1 : 1;
  int n;
  if (d < 2) {  // along the row, the rows above and below beside it
    const uint64_t* const row = row_plain_bits_.data() + static_cast<std::size_t>(cy) * row_words_;
    const uint64_t* const above = row_free_bits_.data() + static_cast<std::size_t>(cy + 1) * row_words_;
    const uint64_t* const below = row_free_bits_.data() + static_cast<std::size_t>(cy - 1) * row_words_;
    const int c = scan_line(row, above, below, cx, dir, xy(to).y == cy ? xy(to).x : -1);
    n = cy * pw_ + c;
  } else {  // along the column, the columns right and left beside it
    const uint64_t* const col = col_plain_bits_.data() + static_cast<std::size_t>(cx) * col_words_;
    const uint64_t* const right = col_free_bits_.data() + static_cast<std::size_t>(cx + 1) * col_words_;
    const uint64_t* const left = col_free_bits_.data() + static_cast<std::size_t>(cx - 1) * col_words_;
    const int c = scan_line(col, right, left, cy, dir, xy(to).x == cx ? xy(to).y : -1);
    n = c * pw_ + cx;
  }
  return free_[n] ? n : -1;
}

template <bool kWeighted>
int AStarPlanner::jump_diagonal(int n, int sx, int sy, int to) const {
  // sx = +-1 (x step), sy = +-pw_ (y step); n was entered diagonally without cutting a corner
  // from a plain node (so n is plain or blocked), or is plain itself.
  const int dx = sx > 0 ? 0 : 1, dy = sy > 0 ? 2 : 3;
  for (;;) {
    if (!free_[n]) return -1;
    if (n == to || (kWeighted && plain_[n] != 1)) return n;  // the target, or next to a heavier node
    if (jump_straight(n, dx, to) >= 0 || jump_straight(n, dy, to) >= 0) return n;
    if (!free_[n + sx] || !free_[n + sy]) return -1;  // the next diagonal step would cut a corner
    n += sx + sy;
  }
}

template <bool kWeighted, class Open>
bool AStarPlanner::jump_search(Open& open, int from, int to, const AStarOptions& options, std::size_t* expansions) {
  // Uniform grids (every plain node is free, no premium): the flat case's code, no lookups.
  const SearchHeuristic h_search =
      kWeighted ? search_heuristic(from, to, options) : SearchHeuristic{0.0, 0, 0, 0, nullptr, nullptr, nullptr};
  const double chi = options.chi;
  const int tx = xy(to).x, ty = xy(to).y;
  auto h_grid = [&](int n) {
    if (kWeighted) return h_search(xy(n).x, xy(n).y);
    const double dx = std::abs(xy(n).x - tx), dy = std::abs(xy(n).y - ty);
    return chi * (0.41421356237309504880 * std::min(dx, dy) + std::max(dx, dy));
  };
  auto h = [&](int n) { return lm_active_ > 0 ? std::max(h_grid(n), landmark_h(n)) : h_grid(n); };
  auto plain = [&](int k) { return kWeighted ? plain_[k] == 1 : true; };
  const uint32_t open_stamp = gen_, closed_stamp = gen_ + 1;
  state_[from] = {0.0, -1, open_stamp};
  open.clear();
  ties_.clear();
  open.push(h(from), from);
  double fx = 0;  // f of the node being expanded: successors that tie with it skip the heap (as in A*)
  auto steps_between = [&](int a, int b) { return std::max(std::abs(xy(b).x - xy(a).x), std::abs(xy(b).y - xy(a).y)); };
  // A jump from x in direction (dx, dy) (each -1, 0 or 1): relax the jump point it finds. From a
  // plain node every step of the jump costs w0 or sqrt 2 w0; from any other node the first step
  // has its eq. (1) cost and the jump goes on only if it entered a plain node.
  auto relax = [&](int x, double gx, int dx, int dy) {
    const int sx = dx, sy = dy * pw_;
    int y;
    double gy;
    if (dx != 0 && dy != 0) {
      if (!free_[x + sx] || !free_[x + sy]) return;  // no corner cutting
      const int n = x + sx + sy;
      if (!free_[n]) return;
      if (plain(x)) {
        y = jump_diagonal<kWeighted>(n, sx, sy, to);
        if (y < 0) return;
        gy = gx + steps_between(x, y) * w0_diag_;
      } else {
        const double wn = w_[n], side = 0.5 * (static_cast<double>(w_[x + sx]) + w_[x + sy]);
        const double c1 = std::sqrt(wn * wn + side * side);  // eq. (1), diagonal
        y = plain_[n] == 1 ? jump_diagonal<kWeighted>(n, sx, sy, to) : n;
        if (y < 0) return;
        gy = gx + c1 + (steps_between(x, y) - 1) * w0_diag_;
      }
    } else {
      const int d = dx > 0 ? 0 : dx < 0 ? 1 : dy > 0 ? 2 : 3;
      if (plain(x)) {
        y = jump_straight(x, d, to);
        if (y < 0) return;
        gy = gx + steps_between(x, y) * w0_lat_;
      } else {
        const int n = x + sx + sy;
        if (!free_[n]) return;
        const double c1 = w_[n];  // eq. (1), lateral
        y = n;
        // Entering the plain node n from a node that is not plain: n is a jump point when it has
        // a forced neighbour (the tables and bits hold this only for plain predecessors).
        if (plain_[n] == 1 && n != to && !has_forced_neighbour(n, sx + sy, sy == 0 ? pw_ : 1)) {
          y = jump_straight(n, d, to);
          if (y < 0) return;
        }
        gy = gx + c1 + (steps_between(x, y) - 1) * w0_lat_;
      }
    }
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
    if (sx.parent < 0 || !plain(x)) {  // the start, or expanded as A* does: every direction
      for (int d = 0; d < 8; ++d) relax(x, gx, kStepX[d], kStepY[d]);
      continue;
    }
    const int px = xy(sx.parent).x, py = xy(sx.parent).y;
    const int dx = (xy(x).x > px) - (xy(x).x < px), dy = (xy(x).y > py) - (xy(x).y < py);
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

template bool AStarPlanner::jump_search<false, QuaternaryHeap>(QuaternaryHeap&, int, int, const AStarOptions&,
                                                               std::size_t*);
template bool AStarPlanner::jump_search<false, RadixHeap>(RadixHeap&, int, int, const AStarOptions&, std::size_t*);
template bool AStarPlanner::jump_search<true, QuaternaryHeap>(QuaternaryHeap&, int, int, const AStarOptions&,
                                                              std::size_t*);
template bool AStarPlanner::jump_search<true, RadixHeap>(RadixHeap&, int, int, const AStarOptions&, std::size_t*);

}  // namespace bilateral::core
