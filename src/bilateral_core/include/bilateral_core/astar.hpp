// A* path generator (paper section III): f = g + h, local cost eq. (1), heuristic with
// admissibility factor chi, 8-connected, no corner cutting by default, unreachable target
// redefined as the reached node of least h (III-C).
//
// The search state is the thesis's lookup table M(X, n) (section 3.3.1) as flat arrays over a
// grid padded with one blocked border node (no bounds checks in the inner loop); generation
// stamps make a new query O(1) to reset; the open list is a binary heap with lazy deletion.
#pragma once
#include <cstdint>
#include <vector>

#include "bilateral_core/travel_weight.hpp"

namespace bilateral::core {

struct AStarOptions {
  double chi = 0.99;                 // admissibility factor, (0, 1]
  bool allow_corner_cutting = false;  // the thesis's worked example cuts corners; we do not by default
  void validate() const;
};

enum class PlanStatus {
  Reached,           // a path to the requested target
  TargetRedefined,   // target unreachable: path to x_{h,min}, the reached node of least h
  StartBlocked,      // no traversable node near the start
};
const char* to_string(PlanStatus s);

struct Cell {
  int i = 0;
  int j = 0;
  bool operator==(const Cell& o) const { return i == o.i && j == o.j; }
};

struct PlanResult {
  PlanStatus status = PlanStatus::StartBlocked;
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

  /// Plans from the node nearest `start` to the node nearest `target`.
  PlanResult plan(const Vec2& start, const Vec2& target, const AStarOptions& options = {});
  PlanResult plan(Cell start, Cell target, const AStarOptions& options = {});

  /// Search state after the last query, for inspection (thesis Figs. 2-5 values).
  bool closed(Cell c) const;
  bool opened(Cell c) const;
  double g(Cell c) const;  // +inf if never reached
  double h(Cell c, Cell target, double chi) const;

 private:
  struct HeapEntry {
    double f;
    double h;
    int32_t node;
  };
  int padded(Cell c) const { return (c.j + 1) * pw_ + (c.i + 1); }
  Cell unpadded(int k) const { return {k % pw_ - 1, k / pw_ - 1}; }
  void push(double f, double h, int32_t node);
  HeapEntry pop();

  const WeightGrid& weights_;
  int pw_ = 0;  // padded width
  int ph_ = 0;
  std::vector<float> w_;         // padded weights
  std::vector<uint8_t> free_;    // padded traversability
  std::vector<double> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> seen_;   // == gen_: g_ and parent_ valid
  std::vector<uint32_t> closed_; // == gen_: closed
  std::vector<HeapEntry> heap_;
  uint32_t gen_ = 0;
};

}  // namespace bilateral::core
