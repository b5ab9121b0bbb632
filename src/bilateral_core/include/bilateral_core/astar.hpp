// A* path generator (paper section III): f = g + h, local cost eq. (1), heuristic with
// admissibility factor chi, 8-connected, no corner cutting by default, unreachable target
// redefined as the reached node of least h (III-C).
//
// The search state is the thesis's lookup table M(X, n) (section 3.3.1) as flat arrays over a
// grid padded with one blocked border node (no bounds checks in the inner loop); generation
// stamps make a new query O(1) to reset; the open list is a 4-ary heap with lazy deletion.
// On weighted grids the search adds an admissible lower bound of the weight premium to h: the
// rings around the target (ring_premium: a target inside a high-weight band is not a worst
// case) and the rows and columns between node and target (axis_premium: a door through a wall,
// whose weight band every path must cross, is paid for in h, not by flooding the room).
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "bilateral_core/node_array.hpp"
#include "bilateral_core/open_list.hpp"
#include "bilateral_core/travel_weight.hpp"

namespace bilateral::core {

// The search's parameters (path_generator's table, the scenario's hold_clearance; param_decl.hpp).
namespace astar_decl {
inline constexpr ParamDecl chi = ParamDecl{"chi", 0.99, 0, 1, true, "", "admissibility factor of the heuristic h"};
// The thesis's worked example cuts corners; we do not by default.
inline constexpr FlagDecl allow_corner_cutting{"allow_corner_cutting", false, "diagonal steps past a blocked node"};
// x_{h,min} of an unreachable target is chosen among the reachable nodes at least this far from
// every obstacle (a point the UAV can hold); if none is, the node of most clearance within this
// distance of the closest reachable node (0: the thesis's rule, the closest node itself).
inline constexpr ParamDecl redefined_clearance =
    real_param("redefined_clearance", 0.0, 0, 10, "m", "clearance of a redefined target (0: the thesis's rule)");
}  // namespace astar_decl

struct AStarOptions {
  double chi = astar_decl::chi.default_value;
  bool allow_corner_cutting = astar_decl::allow_corner_cutting.default_value;
  // Jump point search without corner cutting (jumps across the nodes of least weight, A*
  // steps elsewhere); false: plain A* (the benchmarks' comparison).
  bool jump_points = true;
  double redefined_clearance = astar_decl::redefined_clearance.default_value;
  // The differential heuristic of AStarPlanner::build_landmarks, where built; false: without it
  // (the benchmarks' comparison).
  bool landmarks = true;
  void validate() const;
};

enum class PlanStatus {
  Reached,          // a path to the requested target
  TargetRedefined,  // target unreachable: path to x_{h,min}, the reached node of least h
  StartBlocked,     // no traversable node near the start
};
const char* to_string(PlanStatus s);

struct Cell {
  int i = 0;
  int j = 0;
  bool operator==(const Cell& o) const { return i == o.i && j == o.j; }
};

struct PlanResult {
  PlanStatus status = PlanStatus::StartBlocked;
  // TargetRedefined: without corner cutting the target's unreachability is known from the
  // connected components before searching, and x_{h,min} (least h over the reachable nodes
  // with the redefined clearance, else the node of most clearance near the closest one; ties
  // to the lowest node index) is searched for directly.
  std::vector<Cell> cells;     // from start to (possibly redefined) target
  std::vector<Vec2> points;    // the same in world coordinates
  Cell target;                 // the target actually used (x_t, or x_{h,min})
  double cost = 0.0;           // g(x_t) in weight * grid-step units
  double length_m = 0.0;       // Euclidean length of the path, metres
  std::size_t expansions = 0;  // nodes closed
};

class AStarPlanner {
 public:
  explicit AStarPlanner(const WeightGrid& weights);
  /// The grid's traversability changed at these nodes (grid indices: WeightGrid::set_r_s, the
  /// influenced mode's r_s step): the tables follow, bit for bit those of a planner built on the
  /// changed grid, without rebuilding the ones that do not depend on it.
  void update(const std::vector<int32_t>& changed);

  /// A differential heuristic for a grid that does not change (Goldberg and Harrelson, ALT,
  /// SODA 2005; Sturtevant et al., IJCAI 2009): the exact eq. (1) distance from each of `count`
  /// landmarks to every node (one Dijkstra each; landmarks placed apart, each the node farthest
  /// from those before it), so that h = max(the search's h, chi |d(l, target) - d(l, n)|) over the
  /// landmarks l (on weighted grids d(l, target) - d(l, n): eq. (1) is not symmetric), which the triangle inequality
  /// makes admissible and consistent: an exact search expands fewer nodes where the octile distance is far below the
  /// real one (rooms, mazes, random obstacles). 4 bytes per node and landmark. update() drops them (the distances no
  /// longer hold); count 0 drops them too. Without corner cutting only.
  void build_landmarks(int count);
  int landmark_count() const { return lm_count_; }

  /// Plans from the node nearest `start` to the node nearest `target`. A start on a
  /// non-traversable node (e.g. pushed into the hard-clearance band) plans from the nearest
  /// traversable node within 0.5 m instead, so the UAV is led back out.
  PlanResult plan(const Vec2& start, const Vec2& target, const AStarOptions& options = {});
  PlanResult plan(Cell start, Cell target, const AStarOptions& options = {});

  /// Search state after the last query, for inspection (thesis Figs. 2-5 values).
  bool closed(Cell c) const;
  bool opened(Cell c) const;
  double g(Cell c) const;  // +inf if never reached
  double h(Cell c, Cell target, double chi) const;

 private:
  // g, parent and the search stamp of a node side by side: one cache line per visit.
  struct NodeState {
    double g;
    int32_t parent;
    uint32_t stamp;  // == gen_: opened in this query; == gen_ + 1: closed
  };
  int padded(Cell c) const { return (c.j + 1) * pw_ + (c.i + 1); }
  Cell unpadded(int k) const { return {k % pw_ - 1, k / pw_ - 1}; }
  // h of the search: chi times the octile distance plus the largest of the ring, row and
  // column premiums (search_heuristic() fills them for one query).
  struct SearchHeuristic {
    double chi;
    int tx, ty, d_max;
    const double *ring, *row, *col;
    double operator()(int x, int y) const {
      const int dx = std::abs(x - tx), dy = std::abs(y - ty);
      const int d = std::min(std::max(dx, dy), d_max);
      const double p = std::max(ring[d], std::max(row[y], col[x]));
      return chi * (0.41421356237309504880 * std::min(dx, dy) + std::max(dx, dy)) + p;
    }
  };
  SearchHeuristic search_heuristic(int from, int to, const AStarOptions& options);
  // The differential heuristic's term for node n (0 without landmarks): lm_scale_ times the
  // largest |d(l, to) - d(l, n)| over the landmarks usable for this query's target.
  void landmark_query(int from, int to, const AStarOptions& options);
  double landmark_h(int n) const {
    const float* const d = lm_dist_.data() + static_cast<size_t>(n) * lm_count_;
    // The difference of two floats is exact in double: no rounding beyond the stored values.
    double m = 0.0;
    if (lm_symmetric_) {
      for (int a = 0; a < lm_active_; ++a) {
        const double e = std::abs(static_cast<double>(lm_to_[a]) - d[lm_index_[a]]);
        m = e > m ? e : m;
      }
    } else {
      for (int a = 0; a < lm_active_; ++a) {
        const double e = static_cast<double>(lm_to_[a]) - d[lm_index_[a]];
        m = e > m ? e : m;
      }
    }
    return lm_scale_ * m;
  }
  void begin_query();  // a new generation of stamps
  int ring_premium(int to, int d_start);
  void axis_premium(int to);
  template <bool kUniform, class Open>
  bool search(Open& open, int from, int to, const AStarOptions& options, std::size_t* expansions, int* best_h_node);
  // Jump point search (jump_point_search.cpp) without corner cutting: jumps across the nodes of
  // the grid's least weight, A* steps elsewhere.
  template <bool kWeighted, class Open>
  bool jump_search(Open& open, int from, int to, const AStarOptions& options, std::size_t* expansions);
  // The jump point of a straight jump from x in cardinal direction d (0 east, 1 west, 2 north,
  // 3 south: steps +1, -1, +pw_, -pw_), or the target if it lies on the way, or -1.
  int jump_straight(int x, int d, int to) const;
  template <bool kWeighted>
  int jump_diagonal(int n, int sx, int sy, int to) const;
  void build_straight_jumps();
  // Without the tables: straight jumps on bits, 64 nodes a step (jump_point_search.cpp).
  int jump_straight_bits(int x, int d, int to) const;
  void build_jump_bits();
  void set_jump_bits(int k, int x, int y);
  void derive_from_traversability();  // uniform_, the jump tables, the line minima, the components
  void classify_plain();              // plain_: the nodes jumps may pass
  uint8_t plain_class(int k) const;   // plain_ of one node
  // Node m entered moving by step s (sides +-o) is a jump point: a free side node whose
  // predecessor on its line (side - s) is blocked can only be reached optimally through m.
  bool has_forced_neighbour(int m, int s, int o) const;
  void label_components();
  // JPS+ style, built once for a uniform grid that no update changed (jump_tables_): for each
  // plain node and cardinal direction, k > 0 if the first jump point of a straight jump is k
  // steps away, else -k: k plain steps, then blocked. A straight jump is a lookup, a diagonal
  // one a lookup per diagonal step.
  NodeVector<int32_t> straight_jump_[4];
  bool jump_tables_ = false;
  // Otherwise bits per row and per column (the transpose) of the free and the plain nodes, one
  // word more per line than its nodes need.
  std::vector<uint64_t> row_free_bits_, row_plain_bits_, col_free_bits_, col_plain_bits_;
  int row_words_ = 0, col_words_ = 0;
  bool updated_ = false;  // update() has changed the grid: it may change again (no tables)
  // 1: a traversable node of the grid's least weight w0 whose eight neighbours are blocked or of
  // weight w0 too ("plain": eq. (1) costs w0 and sqrt 2 w0 around it, the flat case's rules hold
  // there); 2: of weight w0 but next to a heavier traversable node (a jump ends here, the node
  // is expanded as A* does); 0: heavier, or blocked.
  NodeVector<uint8_t> plain_;
  // Traversable nodes of weight w0 and heavier: update() sees when either count reaches 0 (the
  // least weight or the uniformity changes: everything is derived again).
  int64_t count_w0_ = 0, count_heavy_ = 0;
  std::vector<uint8_t> line_redo_rows_, line_redo_cols_;       // update(): lines whose minimum may rise
  static constexpr std::size_t kRadixHeapMinNodes = 1u << 16;  // measured: bench_planner

  const WeightGrid& weights_;
  int pw_ = 0;  // padded width
  int ph_ = 0;
  // Per padded node (node_array.hpp): memory a new map writes once.
  NodeVector<float> w_;       // padded weights
  NodeVector<uint8_t> free_;  // padded traversability
  struct FreeState {
    size_t bytes;
    void operator()(NodeState* p) const { free_node_array(p, bytes); }
  };
  std::unique_ptr<NodeState[], FreeState> state_{nullptr, FreeState{0}};  // zero-filled: see the constructor
  size_t nodes_ = 0;
  struct XY {
    int32_t x, y;
  };
  // Padded coordinates of node k: k / pw_ by a multiplication (Lemire, Kaser and Kurz, "Faster
  // remainder by direct computation", 2019: exact for every 32-bit k), not a division in the
  // inner loop, nor a table of 8 bytes per node (what it replaced: 2.4 MB of the 1 cm door
  // room's set-up).
  XY xy(int k) const {
    __extension__ using Wide = unsigned __int128;
    const int y = static_cast<int>((static_cast<Wide>(row_magic_) * static_cast<uint32_t>(k)) >> 64);
    return {k - y * pw_, y};
  }
  uint64_t row_magic_ = 0;
  bool uniform_ = true;                                 // every traversable node has the same weight
  float w0_ = 1.0f;                                     // the least traversable weight
  double w0_lat_ = 1.0, w0_diag_ = 1.4142135623730951;  // eq. (1) between nodes of weight w0
  std::vector<double> premium_;   // per query: lower bound of the weight premium by ring (ring_premium)
  std::vector<double> ring_min_;  // per query: least traversable weight of each ring
  // Per grid: least traversable weight of each padded row and column (+inf: none traversable).
  std::vector<float> row_min_, col_min_;
  // Per query: lower bound of the weight premium of reaching the target's row from each row,
  // and its column from each column (axis_premium).
  std::vector<double> row_premium_, col_premium_;
  // Connected components of the traversable nodes (4-connectivity: without corner cutting a
  // diagonal step needs both lateral neighbours free, so it never joins two components).
  // An unreachable target is known before searching, and x_{h,min} is found by scanning rings
  // of nodes around the target instead of exhausting the component with A* (the thesis's
  // worst case, Fig. 4).
  NodeVector<int32_t> component_;                     // per padded node, -1 if blocked
  std::vector<int32_t> label_parent_, label_number_;  // label_components' union-find, kept for reuse
  QuaternaryHeap quaternary_;
  RadixHeap radix_;
  // Successors whose f equals the f being expanded are the heap's minimum anyway (the heuristic
  // is consistent, so f never decreases along a path): they skip the heap and are expanded
  // next, depth-first. On grids most successors tie, so most heap traffic disappears.
  std::vector<OpenEntry> ties_;
  uint32_t gen_ = 0;
  // build_landmarks: node-major distances (lm_dist_[n * lm_count_ + l], +inf outside the
  // landmark's component) and, per query, the usable landmarks' distances to the target.
  NodeVector<float> lm_dist_;
  int lm_count_ = 0;
  int lm_active_ = 0;          // 0: no differential heuristic in this query
  std::vector<float> lm_to_;   // d(l, to) of the usable landmarks
  std::vector<int> lm_index_;  // their indices
  double lm_scale_ = 0.0;      // chi times the rounding margin (landmarks.cpp)
  double lm_margin_ = 1.0;     // the rounding margin of the stored distances
  // Uniform grids' edges cost the same both ways, so d(n, l) = d(l, n) and both bounds
  // d(l, t) - d(l, n) and d(n, l) - d(t, l) hold; eq. (1) on a weighted grid charges the
  // weight of the node entered (d(n, l) != d(l, n)), so only the first, from the distances
  // out of the landmark, is a bound there.
  bool lm_symmetric_ = true;
};

}  // namespace bilateral::core
