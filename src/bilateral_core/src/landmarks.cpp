// The differential heuristic (AStarPlanner::build_landmarks): exact distances from a few
// landmarks, by the planner's own search run to exhaustion with h = 0 (Dijkstra over the same
// eq. (1) edges, no corner cutting), and per query the landmarks usable for the target.
//
// Rounding: the distances are stored as floats, each within e = D_max 2^-24 of the exact one
// (D_max the largest). For an edge (n, m) of cost c >= c_min (the least lateral cost, w0) the
// stored values then differ by at most c + 2e, so |d~(l, t) - d~(l, n)| scaled by
// 1 / (1 + 2e / c_min) changes by at most c along any edge (consistent) and stays below
// d(n, t) for n != t (admissible); the margin (0.9996 on a 1000 x 1000 grid) costs nothing
// measurable in pruning.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bilateral_core/astar.hpp"
#include "bilateral_core/errors.hpp"

namespace bilateral::core {

void AStarPlanner::build_landmarks(int count) {
  if (count < 0 || count > 64) throw ParameterError("landmarks", "count must be in [0, 64]");
  lm_count_ = 0;
  lm_active_ = 0;
  lm_dist_ = NodeVector<float>();
  if (count == 0) return;
  // The largest component: landmarks elsewhere would serve only its own few nodes.
  std::vector<int64_t> size;
  for (size_t k = 0; k < nodes_; ++k) {
    const int32_t c = component_[k];
    if (c < 0) continue;
    if (static_cast<size_t>(c) >= size.size()) size.resize(static_cast<size_t>(c) + 1, 0);
    ++size[static_cast<size_t>(c)];
  }
  if (size.empty()) return;  // nothing traversable
  const int32_t largest = static_cast<int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  int seed = -1;
  for (size_t k = 0; k < nodes_ && seed < 0; ++k)
    if (component_[k] == largest) seed = static_cast<int>(k);

  AStarOptions exhaustive;
  exhaustive.chi = 1.0;
  exhaustive.landmarks = false;
  // Distances from `from` to every node (its component), into g of the search state.
  auto dijkstra = [&](int from) {
    begin_query();
    std::size_t expansions = 0;
    int unused = from;
    const bool large = nodes_ >= kRadixHeapMinNodes;
    if (uniform_)
      large ? search<true>(radix_, from, -1, exhaustive, &expansions, &unused)
            : search<true>(quaternary_, from, -1, exhaustive, &expansions, &unused);
    else
      large ? search<false>(radix_, from, -1, exhaustive, &expansions, &unused)
            : search<false>(quaternary_, from, -1, exhaustive, &expansions, &unused);
  };
  const float kInfF = std::numeric_limits<float>::infinity();
  lm_dist_.assign(nodes_ * static_cast<size_t>(count), kInfF);
  // The least distance of every node to the landmarks so far (the first pass: to the seed);
  // the next landmark is the node where it is largest.
  std::vector<double> nearest(nodes_, std::numeric_limits<double>::infinity());
  dijkstra(seed);
  int next = seed;
  double far = -1.0, d_max = 0.0;
  for (size_t k = 0; k < nodes_; ++k) {
    if (state_[k].stamp != gen_ + 1) continue;
    if (state_[k].g > far) {
      far = state_[k].g;
      next = static_cast<int>(k);
    }
  }
  for (int l = 0; l < count; ++l) {
    dijkstra(next);
    far = -1.0;
    const int here = next;
    for (size_t k = 0; k < nodes_; ++k) {
      if (state_[k].stamp != gen_ + 1) continue;
      const double g = state_[k].g;
      lm_dist_[k * static_cast<size_t>(count) + static_cast<size_t>(l)] = static_cast<float>(g);
      d_max = std::max(d_max, g);
      nearest[k] = std::min(nearest[k], g);
      if (nearest[k] > far) {
        far = nearest[k];
        next = static_cast<int>(k);
      }
    }
    if (next == here) break;  // every node is a landmark already (a tiny component)
  }
  lm_count_ = count;
  lm_symmetric_ = uniform_;
  // The rounding margin (see the file's header): e = D_max 2^-24 per stored value, c_min = w0.
  const double e = d_max * std::ldexp(1.0, -24);
  lm_margin_ = 1.0 / (1.0 + 2.0 * e / w0_lat_);
}

void AStarPlanner::landmark_query(int from, int to, const AStarOptions& options) {
  lm_active_ = 0;
  if (lm_count_ == 0 || !options.landmarks || options.allow_corner_cutting) return;
  lm_to_.clear();
  lm_index_.clear();
  const float* const d = lm_dist_.data() + static_cast<size_t>(to) * lm_count_;
  for (int l = 0; l < lm_count_; ++l) {
    if (std::isinf(d[l])) continue;  // the landmark lies in another component than the target
    lm_to_.push_back(d[l]);
    lm_index_.push_back(l);
  }
  lm_active_ = static_cast<int>(lm_to_.size());
  lm_scale_ = options.chi * lm_margin_;
  // Where the landmarks know no more than the octile distance at the start (open rooms, sparse
  // random obstacles: the octile distance is nearly exact) they would only cost their lookups:
  // this query goes without them (measured before this rule, 16 landmarks, every scenario
  // query in a loop: arena 29 % and random-32-32-10 18 % slower with them, room-32-32-4 32 %
  // and maze-32-32-2 39 % faster). Either way the heuristic is consistent: the choice changes
  // the work, not the path's cost.
  const double dx = std::abs(xy(from).x - xy(to).x), dy = std::abs(xy(from).y - xy(to).y);
  const double octile = options.chi * (0.41421356237309504880 * std::min(dx, dy) + std::max(dx, dy)) * w0_lat_;
  if (landmark_h(from) < octile + w0_lat_) lm_active_ = 0;
}

}  // namespace bilateral::core
