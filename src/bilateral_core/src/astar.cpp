#include "bilateral_core/astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <limits>

#include "bilateral_core/errors.hpp"

namespace bilateral::core {
namespace {
constexpr double kSqrt2m1 = 0.41421356237309504880;
}

void AStarOptions::validate() const {
  require(astar_decl::chi, chi);
  require(astar_decl::redefined_clearance, redefined_clearance);
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached:
      return "reached";
    case PlanStatus::TargetRedefined:
      return "target_redefined";
    case PlanStatus::StartBlocked:
      return "start_blocked";
  }
  return "?";
}

namespace {
// Neighbour directions: 4 lateral, then 4 diagonal with the two lateral neighbours x11, x22
// that a diagonal step passes (eq. (1)).
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kInf = std::numeric_limits<double>::infinity();

// Calls visit(node, x, y) for every node of the padded grid's interior at Chebyshev distance
// exactly k from (cx, cy) (k = 0: the centre itself), each once.
template <class Visit>
void for_each_in_ring(int cx, int cy, int k, int pw, int ph, Visit&& visit) {
  auto at = [&](int x, int y) {
    if (x >= 1 && y >= 1 && x <= pw - 2 && y <= ph - 2) visit(y * pw + x, x, y);
  };
  if (k == 0) {
    at(cx, cy);
    return;
  }
  for (int x = cx - k; x <= cx + k; ++x) {
    at(x, cy - k);
    at(x, cy + k);
  }
  for (int y = cy - k + 1; y <= cy + k - 1; ++y) {
    at(cx - k, y);
    at(cx + k, y);
  }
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
    const size_t row = static_cast<size_t>(j + 1) * pw_ + 1;
    for (int i = 0; i < g.nx; ++i) {
      const int k = g.index(i, j);
      w_[row + i] = weights.w(k);
      free_[row + i] = weights.traversable(k) ? 1 : 0;
    }
  }
  // Zero-filled pages: a stamp of 0 is "not reached" (every query's stamps are 2 and more).
  // Faulted in here, not by the searches (node_array.hpp: a search must not wait for the kernel).
  state_ = std::unique_ptr<NodeState[], FreeState>(
      static_cast<NodeState*>(allocate_node_array(n * sizeof(NodeState), /*prefault=*/true)),
      FreeState{n * sizeof(NodeState)});
  nodes_ = n;
  row_magic_ = ~uint64_t{0} / static_cast<uint64_t>(pw_) + 1;
  derive_from_traversability();
}

void AStarPlanner::derive_from_traversability() {
  const size_t n = free_.size();
  float w_lo = std::numeric_limits<float>::infinity(), w_hi = -w_lo;
  for (size_t k = 0; k < n; ++k) {
    if (!free_[k]) continue;
    w_lo = std::min(w_lo, w_[k]);
    w_hi = std::max(w_hi, w_[k]);
  }
  uniform_ = !(w_hi > w_lo);
  w0_ = 1.0f;
  w0_lat_ = 1.0;
  w0_diag_ = 1.4142135623730951;
  if (w_lo < std::numeric_limits<float>::infinity()) {
    w0_ = w_lo;
    w0_lat_ = w_lo;
    w0_diag_ = std::sqrt(2.0 * static_cast<double>(w_lo) * w_lo);  // eq. (1) with all three weights w0
  }
  count_w0_ = count_heavy_ = 0;
  for (size_t k = 0; k < n; ++k) {
    count_w0_ += free_[k] && w_[k] == w0_;
    count_heavy_ += free_[k] && w_[k] != w0_;
  }
  classify_plain();
  // JPS+ tables for the grids that never change and are uniform (the Moving AI maps, the
  // ignoring mode's grid, the referee's reachability grid): many queries share them. A weighted
  // grid's jumps are short (they end at its bands) and an r_s step would have to rebuild them
  // (on the 1001 x 1001 re-planning benchmark the tables were 43 % of an update): jumps there
  // scan 64 nodes a step (block-based jumps on bits of the traversability, which an r_s step
  // updates node by node).
  jump_tables_ = false;
  if (uniform_ && !updated_)
    build_straight_jumps();
  else
    build_jump_bits();
  // The least traversable weight per row and column, for axis_premium.
  row_min_.assign(static_cast<size_t>(ph_), std::numeric_limits<float>::infinity());
  col_min_.assign(static_cast<size_t>(pw_), std::numeric_limits<float>::infinity());
  if (!uniform_) {
    for (int y = 0; y < ph_; ++y) {
      float* const col = col_min_.data();
      float m = row_min_[y];
      const size_t row = static_cast<size_t>(y) * pw_;
      for (int x = 0; x < pw_; ++x) {
        const float w = free_[row + x] ? w_[row + x] : std::numeric_limits<float>::infinity();
        m = std::min(m, w);
        col[x] = std::min(col[x], w);
      }
      row_min_[y] = m;
    }
  }
  label_components();
}

// Connected components of the traversable nodes by two-pass labelling in memory order (the
// node's west and south neighbours are labelled before it; labels that meet are merged with a
// union-find and renumbered in the second pass): sequential reads and writes only, 4-6x faster
// than a breadth-first flood on a million nodes, and re-run on every r_s step.
void AStarPlanner::label_components() {
  const size_t n = free_.size();
  component_.assign(n, -1);
  std::vector<int32_t>& parent = label_parent_;
  parent.clear();
  auto find = [&](int32_t a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];  // path halving
      a = parent[a];
    }
    return a;
  };
  int32_t* const label = component_.data();
  const uint8_t* const free = free_.data();
  // The padded border is blocked: the interior's west and south neighbours always exist.
  for (size_t k = static_cast<size_t>(pw_); k + static_cast<size_t>(pw_) < n; ++k) {
    if (!free[k]) continue;
    const int32_t west = label[k - 1], south = label[k - pw_];
    if (west < 0 && south < 0) {
      label[k] = static_cast<int32_t>(parent.size());
      parent.push_back(label[k]);
    } else if (south < 0) {
      label[k] = west;
    } else if (west < 0 || west == south) {
      label[k] = south;
    } else {
      const int32_t a = find(west), b = find(south);
      label[k] = std::min(a, b);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  // Renumber the roots densely; every label to its root's number.
  std::vector<int32_t>& number = label_number_;
  number.assign(parent.size(), -1);
  int32_t next = 0;
  for (size_t a = 0; a < parent.size(); ++a) {
    const int32_t r = find(static_cast<int32_t>(a));
    if (number[r] < 0) number[r] = next++;
    number[a] = number[r];
  }
  for (size_t k = 0; k < n; ++k)
    if (label[k] >= 0) label[k] = number[label[k]];
}

void AStarPlanner::update(const std::vector<int32_t>& changed) {
  if (changed.empty()) return;
  if (lm_count_ > 0) build_landmarks(0);  // the landmarks' distances no longer hold
  const bool had_tables = jump_tables_;
  updated_ = true;
  const Grid& g = weights_.grid();
  // Only traversability changes (the weights do not). While the least traversable weight w0 and
  // whether any heavier node is traversable stay as they were, what depends on traversability
  // changes near the changed nodes only: plain_ and the jump bits within one node of them, and
  // the line minima of their rows and columns; the components are labelled again (two passes).
  bool global = had_tables || uniform_;
  for (const int32_t k : changed) {
    const int p = padded({k % g.nx, k / g.nx});
    const bool now = weights_.traversable(k);
    if (now == (free_[p] != 0)) continue;
    free_[p] = now ? 1 : 0;
    const float w = w_[p];
    if (now && w < w0_) global = true;  // a new least weight
    if (w == w0_) {
      count_w0_ += now ? 1 : -1;
      if (count_w0_ == 0) global = true;  // no node of the least weight is left
    } else {
      count_heavy_ += now ? 1 : -1;
      if (count_heavy_ == 0) global = true;  // the grid has become uniform
    }
  }
  if (global) {
    derive_from_traversability();
    return;
  }
  const int around[9] = {0, 1, -1, pw_, -pw_, 1 + pw_, 1 - pw_, -1 + pw_, -1 - pw_};
  const float kNone = std::numeric_limits<float>::infinity();
  std::vector<uint8_t>& redo_row = line_redo_rows_;
  std::vector<uint8_t>& redo_col = line_redo_cols_;
  redo_row.assign(static_cast<size_t>(ph_), 0);
  redo_col.assign(static_cast<size_t>(pw_), 0);
  for (const int32_t k : changed) {
    const int x = k % g.nx + 1, y = k / g.nx + 1, p = y * pw_ + x;
    for (const int o : around) {
      const int q = p + o;
      if (xy(q).x < 1 || xy(q).y < 1 || xy(q).x > pw_ - 2 || xy(q).y > ph_ - 2) continue;
      plain_[q] = plain_class(q);
      set_jump_bits(q, xy(q).x, xy(q).y);
    }
    // A node freed can only lower its lines' minima; one blocked at a line's minimum may raise it.
    const float w = w_[p];
    if (free_[p]) {
      row_min_[y] = std::min(row_min_[y], w);
      col_min_[x] = std::min(col_min_[x], w);
    } else {
      if (w == row_min_[y]) redo_row[y] = 1;
      if (w == col_min_[x]) redo_col[x] = 1;
    }
  }
  // The least traversable weight of the count nodes first, first + step, ...
  auto least = [&](int first, int step, int count) {
    float m = kNone;
    for (int k = 0, n = first; k < count; ++k, n += step)
      if (free_[n]) m = std::min(m, w_[n]);
    return m;
  };
  for (int y = 0; y < ph_; ++y)
    if (redo_row[y]) row_min_[y] = least(y * pw_, 1, pw_);
  for (int x = 0; x < pw_; ++x)
    if (redo_col[x]) col_min_[x] = least(x, pw_, ph_);
  label_components();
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
  // The UAV may hover closer to a wall than the blocked radius or the hard clearance: start
  // from the nearest traversable node within reach of that band instead.
  if (!free_[padded(sc)]) {
    double best = std::numeric_limits<double>::infinity();
    Cell found = sc;
    const int reach =
        std::max(3, static_cast<int>(std::ceil((weights_.hard_clearance() + grid.resolution) / grid.resolution)));
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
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

// A lower bound of the weight still to pay on the way into `to`, by Chebyshev distance D from
// it. A path from D away enters each ring k < D around `to` (the nodes exactly k away), the
// first time from ring k + 1. Split every step's cost into its unit length (1 or sqrt 2, whose
// sum the octile distance bounds) and an excess: entering ring k laterally costs w >= m_k
// (eq. (1); m_k the least weight in ring k), an excess of m_k - 1; diagonally it costs
// sqrt(w^2 + side^2) where both side nodes lie in ring k or k + 1, so side >= s_k =
// min(m_k, m_k+1), an excess of sqrt(m_k^2 + s_k^2) - sqrt 2. premium[D] = sum_{k<D} e_k with e_k
// the smaller of the two, added to the octile distance, is admissible, and consistent (a step
// from ring D to ring D - 1 pays at least the term it removes).
// Why: with eq. (2) weights the target often sits in the high-weight band next to an obstacle
// (always so for x_{h,min}, thesis Fig. 4); with the octile distance alone A* first expands
// every cheap node whose g + h is below the band's premium, i.e. most of the grid.
// Rings are scanned outwards up to the start's distance and stop at the first ring of weight
// 1 (beyond, the bound stays constant: still admissible and consistent); uniform grids skip
// it. Returns the last D with its own premium entry.
int AStarPlanner::ring_premium(int to, int d_start) {
  premium_.assign(1, 0.0);
  if (uniform_) return 0;
  const int cx = xy(to).x, cy = xy(to).y;
  ring_min_.clear();
  for (int k = 0; k <= d_start; ++k) {
    float m = std::numeric_limits<float>::infinity();
    for_each_in_ring(cx, cy, k, pw_, ph_, [&](int n, int, int) {
      if (free_[n] && w_[n] < m) m = w_[n];
    });
    ring_min_.push_back(m);
    if (m <= 1.0f) break;  // weight 1 (or less): no more premium from here on
  }
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < ring_min_.size(); ++k) {
    const double m = ring_min_[k];
    if (m == std::numeric_limits<double>::infinity()) {  // no traversable node in this ring
      premium_.push_back(sum);
      continue;
    }
    // Without corner cutting both side nodes of a diagonal are traversable, in ring k or k + 1.
    const double side = std::max(1.0, std::min<double>(m, ring_min_[k + 1]));
    const double e = std::min(m - 1.0, std::sqrt(m * m + side * side) - std::sqrt(2.0));
    sum += std::max(0.0, e);
    premium_.push_back(sum);  // premium_[k + 1]: rings 0..k
  }
  return static_cast<int>(premium_.size()) - 1;
}

namespace {
// The least excess over its unit length (1 or sqrt 2) of a step that enters a line of nodes
// (a row or a column) of least weight m from the neighbouring line of least weight m_from:
// laterally w >= m (eq. (1)), an excess of m - 1; diagonally sqrt(w^2 + side^2) with one side
// node on each of the two lines, so side >= (m + m_from) / 2, an excess of
// sqrt(m^2 + side^2) - sqrt 2. A line with no traversable node (m_from infinite) cannot be
// left: any value is a bound there, the entered line's own m is taken.
double line_entry_excess(double m, double m_from) {
  if (std::isinf(m)) return 0.0;  // cannot be entered: no path crosses it (components say so)
  const double side = std::max(1.0, std::isinf(m_from) ? m : 0.5 * (m + m_from));
  return std::max(0.0, std::min(m - 1.0, std::sqrt(m * m + side * side) - std::sqrt(2.0)));
}

// premium[k] for every line k: the sum of the entry excesses of the lines a path from line k
// must enter, one after the other, to reach line `to` (a step changes a node's row and column
// by at most one, so every line between is entered at least once, from its neighbour farther
// from `to`).
void line_premium(const std::vector<float>& line_min, int to, std::vector<double>& premium) {
  const int n = static_cast<int>(line_min.size());
  premium.assign(static_cast<size_t>(n), 0.0);
  for (int k = to + 1; k < n; ++k) premium[k] = premium[k - 1] + line_entry_excess(line_min[k - 1], line_min[k]);
  for (int k = to - 1; k >= 0; --k) premium[k] = premium[k + 1] + line_entry_excess(line_min[k + 1], line_min[k]);
}
}  // namespace

// The rows and columns between a node and the target, as ring_premium's rings: a path from
// row y to the target's row enters every row between, each at an excess of at least its
// line_entry_excess, whatever columns it takes (and the same for columns). A wall with a door
// puts a band of weights across the whole room on every row near it except at the door, where
// the least weight of each row is the door's: h then carries the door's premium, which the
// octile distance and the rings (squares around the target, whose sides pass through cheap
// nodes) miss, and A* no longer floods the room with g + h below it (the 1 cm door room: 153k
// expansions without). h(x) + max(ring, row, column premium) is admissible and consistent, as
// each of the three is (the maximum of consistent heuristics is consistent); they are not added:
// one diagonal step can enter a ring, a row and a column at once.
void AStarPlanner::axis_premium(int to) {
  row_premium_.assign(static_cast<size_t>(ph_), 0.0);
  col_premium_.assign(static_cast<size_t>(pw_), 0.0);
  if (uniform_) return;
  line_premium(row_min_, xy(to).y, row_premium_);
  line_premium(col_min_, xy(to).x, col_premium_);
}

// The search's h adds a lower bound of the weight premium still to pay near `to` (see
// ring_premium() and axis_premium()); on uniform grids it is 0, and with corner cutting (the
// thesis's worked example, whose search order the tests reproduce) it is not used: the thesis's
// h alone. chi scales the thesis's distance term only: the premium is a lower bound on its own,
// and chi * octile + premium stays admissible and consistent for any chi in (0, 1].
AStarPlanner::SearchHeuristic AStarPlanner::search_heuristic(int from, int to, const AStarOptions& options) {
  const int tx = xy(to).x, ty = xy(to).y;
  int d_max = 0;
  premium_.assign(1, 0.0);
  row_premium_.assign(static_cast<size_t>(ph_), 0.0);
  col_premium_.assign(static_cast<size_t>(pw_), 0.0);
  if (!options.allow_corner_cutting) {
    d_max = ring_premium(to, std::max(std::abs(xy(from).x - tx), std::abs(xy(from).y - ty)));
    axis_premium(to);
  }
  return SearchHeuristic{options.chi, tx, ty, d_max, premium_.data(), row_premium_.data(), col_premium_.data()};
}

// One A* run from `from` to `to` over the eq. (1) edges; returns whether `to` was closed.
template <bool kUniform, class Open>
bool AStarPlanner::search(Open& open, int from, int to, const AStarOptions& options, std::size_t* expansions,
                          int* best_h_node) {
  const double chi = options.chi;
  const int tx = xy(to).x, ty = xy(to).y;
  auto heuristic = [&](int x, int y) {  // the thesis's h (paper III-B), which defines x_{h,min}
    const double dx = std::abs(x - tx), dy = std::abs(y - ty);
    return chi * (kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy));
  };
  // to < 0: every node of from's component, h = 0 (Dijkstra: build_landmarks).
  const SearchHeuristic h_search =
      to >= 0 ? search_heuristic(from, to, options) : SearchHeuristic{0.0, 0, 0, 0, nullptr, nullptr, nullptr};
  const bool zero_h = to < 0;
  auto h_of = [&](int n, int x, int y) {
    if (zero_h) return 0.0;
    const double hb = h_search(x, y);
    return lm_active_ > 0 ? std::max(hb, landmark_h(n)) : hb;
  };
  const int offset[8] = {1, -1, pw_, -pw_, 1 + pw_, 1 - pw_, -1 + pw_, -1 - pw_};
  const uint32_t open_stamp = gen_, closed_stamp = gen_ + 1;
  const bool cut = options.allow_corner_cutting;

  state_[from] = {0.0, -1, open_stamp};
  const double hs = h_of(from, xy(from).x, xy(from).y);
  open.clear();
  ties_.clear();
  open.push(hs, from);
  double best_h = heuristic(xy(from).x, xy(from).y), best_h_g = 0.0;
  *best_h_node = from;

  while (!ties_.empty() || !open.empty()) {
    double fx;  // read field by field (see QuaternaryHeap::push)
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
    const XY at = xy(x);
    const int xx = at.x, yx = at.y;
    if (options.allow_corner_cutting) {  // x_{h,min} of the thesis's exhaustive search
      const double hx = heuristic(xx, yx);
      if (hx < best_h || (hx == best_h && sx.g < best_h_g)) {
        best_h = hx;
        best_h_g = sx.g;
        *best_h_node = x;
      }
    }
    if (x == to) return true;
    const double gx = sx.g;
    for (int d = 0; d < 8; ++d) {
      const int y = x + offset[d];
      double c;
      if (kUniform) {
        // One weight w0 everywhere: eq. (1) is w0 laterally and sqrt(2) w0 diagonally. Reading
        // the 1-byte traversability instead of the cost tables keeps large grids in cache.
        if (!free_[y]) continue;
        if (d >= 4 && !(free_[x + kDx[d]] && free_[x + kDy[d] * pw_])) continue;
        c = d < 4 ? w0_lat_ : w0_diag_;
      } else if (d < 4) {
        if (!free_[y]) continue;
        c = w_[y];  // eq. (1), lateral: w of the node entered
      } else {
        // eq. (1), diagonal: from the weights of the node entered and the two side nodes, which
        // without corner cutting must be traversable (with it, they count with their weights
        // whatever they are: the thesis's worked example). Computed here rather than read
        // from a table: three floats next to the node are in cache, a table of four doubles
        // per node is not, and building it cost more than most searches.
        const int x11 = x + kDx[d], x22 = x + kDy[d] * pw_;
        if (!free_[y] || (!cut && !(free_[x11] && free_[x22]))) continue;
        const double wy = w_[y], side = 0.5 * (static_cast<double>(w_[x11]) + w_[x22]);
        c = std::sqrt(wy * wy + side * side);
      }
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
      const double hy = h_of(y, xx + kDx[d], yx + kDy[d]);
      const double fy = gy + hy;
      // Equal up to rounding (g sums steps, h is computed directly): a relative 1e-12 slack
      // changes the order among ties only, never the cost beyond 1e-12 per step.
      if (fy <= fx + 1e-12 * fx) {
        ties_.emplace_back();
        ties_.back().f = fy;
        ties_.back().node = y;
      } else {
        open.push(fy, y);
      }
    }
  }
  return false;
}

void AStarPlanner::begin_query() {
  gen_ += 2;       // stamps: gen_ = opened, gen_ + 1 = closed; older values are stale
  if (gen_ < 2) {  // wrapped around after 2^31 queries: clear once
    for (size_t k = 0; k < nodes_; ++k) state_[k].stamp = 0;
    gen_ = 2;
  }
}

PlanResult AStarPlanner::plan(Cell start, Cell target, const AStarOptions& options) {
  options.validate();
  const Grid& grid = weights_.grid();
  if (start.i < 0 || start.j < 0 || start.i >= grid.nx || start.j >= grid.ny || target.i < 0 || target.j < 0 ||
      target.i >= grid.nx || target.j >= grid.ny) {
    throw ParameterError("start/target", "cell outside the grid");
  }
  PlanResult result;
  begin_query();
  const int s = padded(start);
  const int t = padded(target);
  if (!free_[s]) return result;

  int t_eff = t;
  if (!options.allow_corner_cutting && component_[t] != component_[s]) {
    // Unreachable (III-C): x_t := x_{h,min} over the start's component, then search for it.
    const int tx0 = target.i + 1, ty0 = target.j + 1;
    const int32_t c = component_[s];
    // Scan rings around the target outwards (Chebyshev distance k): the octile distance of a
    // node k away is at least k, so once a component node at octile distance h* is found,
    // rings beyond h* cannot hold a better one. O(h*^2) instead of the component's size.
    // Candidates first need the redefined clearance (a point the UAV can hold); without any
    // such node in the component, every component node is a candidate (the thesis's rule).
    const Grid& g = weights_.grid();
    auto scan = [&](double min_clearance) {
      double best = kInf;  // octile distance (without chi: same order, no rounding ties)
      int32_t best_node = -1;
      const int k_max = std::max(pw_, ph_);
      for (int k = 0; k <= k_max && static_cast<double>(k) <= best; ++k) {
        for_each_in_ring(tx0, ty0, k, pw_, ph_, [&](int n, int x, int y) {
          if (component_[n] != c) return;
          if (min_clearance > 0 && weights_.d_obs(g.index(x - 1, y - 1)) < min_clearance) return;
          const double dx = std::abs(x - tx0), dy = std::abs(y - ty0);
          const double hk = kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy);
          if (hk < best || (hk == best && n < best_node)) {
            best = hk;
            best_node = n;
          }
        });
      }
      return best_node;
    };
    int32_t best_node = options.redefined_clearance > 0 ? scan(options.redefined_clearance) : -1;
    if (best_node < 0) {
      best_node = scan(0.0);
      if (options.redefined_clearance > 0) {
        // No node of the component can be held with the redefined clearance (a closed box, a
        // narrow corridor): the closest node is a corner. Hold instead the node of most
        // clearance within redefined_clearance of it (the box's centre, the corridor's middle),
        // the one closest to the target among equals.
        const int bx = best_node % pw_, by = best_node / pw_;
        const double reach = options.redefined_clearance / g.resolution;
        const int k_max = static_cast<int>(std::ceil(reach));
        double most = weights_.d_obs(g.index(bx - 1, by - 1)), best_h = kInf;
        int32_t held = best_node;
        for (int k = 0; k <= k_max; ++k) {
          for_each_in_ring(bx, by, k, pw_, ph_, [&](int n, int x, int y) {
            if (component_[n] != c || std::hypot(x - bx, y - by) > reach) return;
            const double d = weights_.d_obs(g.index(x - 1, y - 1));
            const double dx = std::abs(x - tx0), dy = std::abs(y - ty0);
            const double hk = kSqrt2m1 * std::min(dx, dy) + std::max(dx, dy);
            if (d > most + 1e-9 || (d > most - 1e-9 && (hk < best_h || (hk == best_h && n < held)))) {
              most = std::max(most, d);
              best_h = hk;
              held = n;
            }
          });
        }
        best_node = held;
      }
    }
    t_eff = best_node;
  }
  int best_h_node = s;
  landmark_query(s, t_eff, options);
  // Large searches get the radix heap; small ones are faster on the 4-ary heap.
  const bool large = nodes_ >= kRadixHeapMinNodes;
  const bool flat = uniform_ && !options.allow_corner_cutting;
  bool reached;
  const bool jumped = !options.allow_corner_cutting && options.jump_points;
  if (jumped) {
    if (uniform_)
      reached = large ? jump_search<false>(radix_, s, t_eff, options, &result.expansions)
                      : jump_search<false>(quaternary_, s, t_eff, options, &result.expansions);
    else
      reached = large ? jump_search<true>(radix_, s, t_eff, options, &result.expansions)
                      : jump_search<true>(quaternary_, s, t_eff, options, &result.expansions);
  } else if (flat) {
    reached = large ? search<true>(radix_, s, t_eff, options, &result.expansions, &best_h_node)
                    : search<true>(quaternary_, s, t_eff, options, &result.expansions, &best_h_node);
  } else {
    reached = large ? search<false>(radix_, s, t_eff, options, &result.expansions, &best_h_node)
                    : search<false>(quaternary_, s, t_eff, options, &result.expansions, &best_h_node);
  }

  // Searching for the real target can only fail with corner cutting (no component shortcut):
  // then x_{h,min} is the explored node of least h, as in the thesis.
  const int end = reached ? t_eff : best_h_node;
  result.status = (reached && t_eff == t) ? PlanStatus::Reached : PlanStatus::TargetRedefined;
  result.target = unpadded(end);
  result.cost = state_[end].g;
  std::size_t length = 1;  // the number of nodes of the path, to allocate it once
  for (int k = end; state_[k].parent != -1; k = state_[k].parent) {
    const int p = state_[k].parent;
    length += static_cast<std::size_t>(std::max(std::abs(xy(p).x - xy(k).x), std::abs(xy(p).y - xy(k).y)));
  }
  result.cells.reserve(length);
  for (int k = end; k != -1; k = state_[k].parent) {
    result.cells.push_back(unpadded(k));
    const int p = state_[k].parent;
    if (!jumped || p < 0) continue;
    // The nodes between two jump points: a straight or diagonal run from k back to p.
    const int dx = (xy(p).x > xy(k).x) - (xy(p).x < xy(k).x), dy = (xy(p).y > xy(k).y) - (xy(p).y < xy(k).y);
    for (int n = k + dx + dy * pw_; n != p; n += dx + dy * pw_) result.cells.push_back(unpadded(n));
  }
  std::reverse(result.cells.begin(), result.cells.end());
  result.points.reserve(result.cells.size());
  for (const Cell& c : result.cells) result.points.push_back(grid.point(c.i, c.j));
  for (size_t k = 1; k < result.points.size(); ++k) result.length_m += (result.points[k] - result.points[k - 1]).norm();
  return result;
}

// landmarks.cpp runs Dijkstra with it (to < 0).
template bool AStarPlanner::search<true, QuaternaryHeap>(QuaternaryHeap&, int, int, const AStarOptions&, std::size_t*,
                                                         int*);
template bool AStarPlanner::search<true, RadixHeap>(RadixHeap&, int, int, const AStarOptions&, std::size_t*, int*);
template bool AStarPlanner::search<false, QuaternaryHeap>(QuaternaryHeap&, int, int, const AStarOptions&, std::size_t*,
                                                          int*);
template bool AStarPlanner::search<false, RadixHeap>(RadixHeap&, int, int, const AStarOptions&, std::size_t*, int*);

}  // namespace bilateral::core
