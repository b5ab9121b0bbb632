// A plain jump point search, the benchmark's second peer beside Boost Graph: written for the
// benchmark from the paper (Harabor and Grastien, "Online Graph Pruning for Pathfinding on Grid
// Maps", AAAI 2011), in the variant without corner cutting that the project's movement rule uses
// (a diagonal step needs both lateral neighbours free; the paper's successor rules restated for
// it in Harabor and Grastien, "Improving Jump Point Search", ICAPS 2014). It is what a careful
// implementer builds from the paper alone: recursive-style jumps that scan node by node (no
// precomputed jump tables), a binary heap with lazy deletion (std::priority_queue), the octile
// heuristic, per-node state reset by generation stamps. Deliberately independent of
// bilateral_core's planner (nothing shared but the 8-connected uniform-cost graph), so that its
// costs, compared query by query, check ours and its times place ours among the field.
// Uniform grids only (one weight everywhere): JPS has no answer for weighted grids.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bilateral::bench {

class ReferenceJps {
 public:
  /// free[j * nx + i] != 0: node (i, j) traversable.
  ReferenceJps(int nx, int ny, std::vector<uint8_t> free);

  struct Result {
    double cost = -1;            // -1: unreachable
    std::size_t expansions = 0;  // jump points taken off the open list
  };
  /// Shortest path cost from node s to node t (indices j * nx + i): straight steps 1, diagonal
  /// steps sqrt(2), no corner cutting.
  Result search(int s, int t);

 private:
  bool free_at(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_ && free_[j * nx_ + i] != 0; }
  /// The first jump point from (i, j) stepping (dx, dy), or -1: a dead end.
  int jump(int i, int j, int dx, int dy, int goal_i, int goal_j) const;
  int jump_straight(int i, int j, int dx, int dy, int goal_i, int goal_j) const;
  void push_successors(int node, int goal);

  int nx_, ny_;
  std::vector<uint8_t> free_;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> seen_, closed_;
  uint32_t generation_ = 0;
};

}  // namespace bilateral::bench
