// The planner's speed-ups must not change its answers: on random weighted grids (eq. (2)-like
// bands of high weight next to obstacles) and on uniform grids, small and large enough for the
// radix heap, every cost equals a plain Dijkstra over the same eq. (1) edges.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <queue>
#include <random>

#include "bilateral_core/astar.hpp"

namespace core = bilateral::core;

namespace {
// Reference: Dijkstra over the eq. (1) graph (8-connected, no corner cutting); with t = {-1, -1}
// it runs to exhaustion and *all gets every node's distance.
double dijkstra(const core::WeightGrid& wg, core::Cell s, core::Cell t, std::vector<double>* all = nullptr) {
  const auto& g = wg.grid();
  std::vector<double> dist(static_cast<size_t>(g.nx) * g.ny, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  auto free = [&](int i, int j) { return i >= 0 && j >= 0 && i < g.nx && j < g.ny && wg.traversable(g.index(i, j)); };
  dist[g.index(s.i, s.j)] = 0;
  pq.push({0, g.index(s.i, s.j)});
  while (!pq.empty()) {
    const auto [d, k] = pq.top();
    pq.pop();
    if (d > dist[k]) continue;
    const int i = k % g.nx, j = k / g.nx;
    if (i == t.i && j == t.j && !all) return d;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !free(i + di, j + dj)) continue;
        const double w = wg.w(g.index(i + di, j + dj));
        double c = w;
        if (di != 0 && dj != 0) {
          if (!free(i + di, j) || !free(i, j + dj)) continue;
          const double side = 0.5 * (wg.w(g.index(i + di, j)) + wg.w(g.index(i, j + dj)));
          c = std::sqrt(w * w + side * side);
        }
        const int y = g.index(i + di, j + dj);
        if (d + c < dist[y]) {
          dist[y] = d + c;
          pq.push({d + c, y});
        }
      }
    }
  }
  if (all) *all = dist;
  return t.i >= 0 ? dist[g.index(t.i, t.j)] : 0.0;
}

// The weight of each node of an n x n grid by its Chebyshev distance to the nearest blocked
// node (table[0..3]; 4 and more: table[4]), like eq. (2)'s band next to an obstacle.
std::vector<float> band_weights(const std::vector<uint8_t>& free, int n, const std::array<float, 5>& table) {
  std::vector<float> w(free.size(), 1.0f);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      int d = 4;  // Chebyshev distance to the nearest blocked cell, capped
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di) {
          const int a = i + di, b = j + dj;
          if (a >= 0 && b >= 0 && a < n && b < n && !free[static_cast<size_t>(b) * n + a])
            d = std::min(d, std::max(std::abs(di), std::abs(dj)));
        }
      w[static_cast<size_t>(j) * n + i] = table[d];
    }
  }
  return w;
}

// Random blocks with a band of decreasing weight around them (like eq. (2): 100 next to an
// obstacle, down to 1 three cells away).
core::WeightGrid banded_grid(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  core::Grid g;
  g.nx = g.ny = n;
  g.resolution = 0.1;
  std::vector<uint8_t> free(static_cast<size_t>(n) * n, 1);
  std::uniform_int_distribution<int> u(0, n - 1);
  for (int b = 0; b < n / 4; ++b) {
    const int ci = u(rng), cj = u(rng), r = 1 + static_cast<int>(rng() % 3);
    for (int j = cj - r; j <= cj + r; ++j)
      for (int i = ci - r; i <= ci + r; ++i)
        if (i >= 0 && j >= 0 && i < n && j < n) free[static_cast<size_t>(j) * n + i] = 0;
  }
  return core::WeightGrid(g, free, band_weights(free, n, {100.0f, 100.0f, 70.0f, 35.0f, 1.0f}));
}

// Walls across the whole grid, horizontal and vertical, each with one to three doors of one to
// six nodes, and the same eq. (2)-like band around them: the rows' and columns' premium
// (axis_premium) is what bounds h here (every row near a horizontal wall has its least weight
// in a door). Also a few free-standing blocks.
core::WeightGrid walled_grid(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  core::Grid g;
  g.nx = g.ny = n;
  g.resolution = 0.1;
  std::vector<uint8_t> free(static_cast<size_t>(n) * n, 1);
  std::uniform_int_distribution<int> u(2, n - 3);
  for (int wall = 0; wall < 4; ++wall) {
    const bool horizontal = wall % 2 == 0;
    const int at = u(rng);
    for (int k = 0; k < n; ++k)
      free[horizontal ? static_cast<size_t>(at) * n + k : static_cast<size_t>(k) * n + at] = 0;
    const int doors = 1 + static_cast<int>(rng() % 3);
    for (int d = 0; d < doors; ++d) {
      const int from = u(rng), width = 1 + static_cast<int>(rng() % 6);
      for (int k = from; k < std::min(n, from + width); ++k)
        free[horizontal ? static_cast<size_t>(at) * n + k : static_cast<size_t>(k) * n + at] = 1;
    }
  }
  for (int b = 0; b < n / 20; ++b) {
    const int ci = u(rng), cj = u(rng);
    free[static_cast<size_t>(cj) * n + ci] = 0;
  }
  return core::WeightGrid(g, free, band_weights(free, n, {100.0f, 90.0f, 60.0f, 20.0f, 1.0f}));
}

// *expansions (if given): the expansions of all queries.
void expect_optimal(const core::WeightGrid& wg, int queries, uint64_t seed, double chi = 1.0, bool jump_points = true,
                    int landmarks = 0, std::size_t* expansions = nullptr) {
  core::AStarPlanner planner(wg);
  planner.build_landmarks(landmarks);
  core::AStarOptions opt;
  opt.chi = chi;
  opt.jump_points = jump_points;
  std::mt19937_64 rng(seed);
  const auto& g = wg.grid();
  std::uniform_int_distribution<int> ui(0, g.nx - 1), uj(0, g.ny - 1);
  int checked = 0;
  while (checked < queries) {
    const core::Cell s{ui(rng), uj(rng)}, t{ui(rng), uj(rng)};
    if (!wg.traversable(g.index(s.i, s.j)) || !wg.traversable(g.index(t.i, t.j))) continue;
    const double ref = dijkstra(wg, s, t);
    const auto r = planner.plan(s, t, opt);
    if (expansions) *expansions += r.expansions;
    if (std::isinf(ref)) {
      EXPECT_EQ(r.status, core::PlanStatus::TargetRedefined);
    } else {
      ASSERT_EQ(r.status, core::PlanStatus::Reached);
      EXPECT_NEAR(r.cost, ref, 1e-9 * std::max(1.0, ref))
          << "(" << s.i << "," << s.j << ")->(" << t.i << "," << t.j << ")";
      // The path's own eq. (1) cost is the reported one (nothing skipped): every step to an
      // 8-neighbour, traversable, no corner cut.
      EXPECT_EQ(r.cells.front(), s);
      EXPECT_EQ(r.cells.back(), t);
      double own = 0;
      for (std::size_t k = 1; k < r.cells.size(); ++k) {
        const core::Cell a = r.cells[k - 1], b = r.cells[k];
        const int di = b.i - a.i, dj = b.j - a.j;
        ASSERT_TRUE(std::max(std::abs(di), std::abs(dj)) == 1) << "a gap in the path at step " << k;
        ASSERT_TRUE(wg.traversable(g.index(b.i, b.j)));
        const double w = wg.w(g.index(b.i, b.j));
        if (di != 0 && dj != 0) {
          ASSERT_TRUE(wg.traversable(g.index(a.i + di, a.j)) && wg.traversable(g.index(a.i, a.j + dj)))
              << "a corner cut at step " << k;
          const double side = 0.5 * (wg.w(g.index(a.i + di, a.j)) + wg.w(g.index(a.i, a.j + dj)));
          own += std::sqrt(w * w + side * side);
        } else {
          own += w;
        }
      }
      EXPECT_NEAR(own, r.cost, 1e-9 * std::max(1.0, ref));
    }
    ++checked;
  }
}

core::WeightGrid uniform_random_grid(int n, double density, uint64_t seed) {
  std::mt19937_64 rng(seed);
  core::Grid g;
  g.nx = g.ny = n;
  g.resolution = 1.0;
  std::vector<uint8_t> free(static_cast<size_t>(n) * n);
  std::bernoulli_distribution obstacle(density);
  for (auto& f : free) f = obstacle(rng) ? 0 : 1;
  return core::WeightGrid(g, free);
}
}  // namespace

TEST(AStarOptimality, WeightedBandsSmallGridEqualsDijkstra) {
  const auto wg = banded_grid(60, 3);  // 4-ary heap, ring premium in h
  expect_optimal(wg, 150, 11);
}

TEST(AStarOptimality, ThesisChiKeepsCostsOptimal) {
  // chi = 0.99 (the default) scales the distance term; the premium is added unscaled.
  const auto wg = banded_grid(60, 4);
  expect_optimal(wg, 100, 15, 0.99);
}

TEST(AStarOptimality, WeightedBandsLargeGridEqualsDijkstra) {
  const auto wg = banded_grid(300, 5);  // above the radix heap threshold (2^16 nodes)
  expect_optimal(wg, 25, 12);
}

// Mutation checked: the diagonal's side weight taken as the larger of the two lines' least
// weights instead of their mean (an overestimate) gives costs above Dijkstra's here.
TEST(AStarOptimality, WalledGridsWithDoorsEqualDijkstra) {
  for (uint64_t seed : {21, 22, 23}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto small = walled_grid(50, seed);
    expect_optimal(small, 120, seed, 1.0);
    expect_optimal(small, 60, seed + 100, 0.99);
  }
  const auto large = walled_grid(280, 24);  // radix heap
  expect_optimal(large, 25, 25, 1.0);
}

TEST(AStarOptimality, UniformRandomGridsEqualDijkstra) {
  for (int n : {50, 300}) {
    expect_optimal(uniform_random_grid(n, 0.25, static_cast<uint64_t>(n)), n == 50 ? 150 : 25, 13);
  }
}

// Jump point search (the flat case: one weight, no corner cutting) against Dijkstra on random
// uniform grids from sparse to dense, with the thesis's chi and without, and against plain A*'s
// work: far fewer expansions, the same costs, valid paths. Mutations checked: a straight jump
// without the forced-neighbour test misses reachable targets here, and a diagonal jump that
// does not stop where its straight sub-jumps find a jump point gives costs above Dijkstra's.
TEST(AStarOptimality, JumpPointSearchOnUniformGridsEqualsDijkstraWithFewerExpansions) {
  for (const double density : {0.05, 0.2, 0.35}) {
    for (const int n : {40, 280}) {
      const auto wg = uniform_random_grid(n, density, static_cast<uint64_t>(1000 * density) + static_cast<uint64_t>(n));
      SCOPED_TRACE("density " + std::to_string(density) + ", n " + std::to_string(n));
      expect_optimal(wg, n == 40 ? 200 : 30, 17, 1.0);
      expect_optimal(wg, n == 40 ? 100 : 15, 19, 0.99);
      expect_optimal(wg, n == 40 ? 50 : 10, 23, 1.0, /*jump_points=*/false);
    }
  }
  // The work: an open 200 x 200 grid with a few walls, corner to corner.
  core::Grid g;
  g.nx = g.ny = 200;
  g.resolution = 1.0;
  std::vector<uint8_t> free(200 * 200, 1);
  for (int j = 20; j < 180; ++j) free[static_cast<size_t>(j) * 200 + 100] = 0;
  for (int i = 30; i < 170; ++i) free[static_cast<size_t>(60) * 200 + i] = 0;
  const core::WeightGrid wg(g, free);
  core::AStarPlanner planner(wg);
  core::AStarOptions jps, plain;
  plain.jump_points = false;
  const auto a = planner.plan(core::Cell{0, 0}, core::Cell{199, 199}, jps);
  const auto b = planner.plan(core::Cell{0, 0}, core::Cell{199, 199}, plain);
  ASSERT_EQ(a.status, core::PlanStatus::Reached);
  EXPECT_NEAR(a.cost, b.cost, 1e-9 * b.cost);
  EXPECT_EQ(a.cells.back(), (core::Cell{199, 199}));
  EXPECT_LT(a.expansions * 20, b.expansions) << a.expansions << " jump points vs " << b.expansions << " nodes";
}

TEST(AStarOptimality, PremiumCutsTheFigure4WorstCase) {
  // A target in the high-weight band: the ring premium keeps A* off most of the cheap grid.
  const auto wg = banded_grid(60, 3);
  core::AStarPlanner planner(wg);
  core::AStarOptions opt;
  opt.chi = 1.0;
  const auto& g = wg.grid();
  core::Cell s{-1, -1}, t{-1, -1};
  // The start: the weight-1 node nearest one corner; the target: the weight-100 node nearest
  // the opposite corner.
  for (int k = 0; k < g.nx * g.ny; ++k) {
    if (!wg.traversable(k)) continue;
    const core::Cell c{k % g.nx, k / g.nx};
    if (wg.w(k) == 1.0f && (s.i < 0 || c.i + c.j < s.i + s.j)) s = c;
    if (wg.w(k) == 100.0f && (t.i < 0 || c.i + c.j > t.i + t.j)) t = c;
  }
  ASSERT_GE(s.i, 0);
  ASSERT_GE(t.i, 0);
  const auto r = planner.plan(s, t, opt);
  ASSERT_EQ(r.status, core::PlanStatus::Reached);
  std::vector<double> dist;
  dijkstra(wg, s, {-1, -1}, &dist);
  const double c_star = dist[g.index(t.i, t.j)];
  EXPECT_NEAR(r.cost, c_star, 1e-9 * c_star);
  // A* with the plain octile h must expand every node with g + h < C*: count them.
  std::size_t plain = 0;
  for (int k = 0; k < g.nx * g.ny; ++k) {
    if (std::isinf(dist[k])) continue;
    if (dist[k] + planner.h(core::Cell{k % g.nx, k / g.nx}, t, 1.0) < c_star) ++plain;
  }
  ASSERT_GT(plain, 500u) << "the query must be a hard one for plain A*";
  EXPECT_LT(r.expansions, plain / 2) << "the premium halves the work at least: " << r.expansions << " vs " << plain;
}

// The differential heuristic (build_landmarks) against Dijkstra: uniform random grids from
// sparse to dense (at 35 % many components: landmarks outside the target's are skipped), the
// weighted banded and walled grids, chi 1 and the thesis's 0.99, jump points and plain A*; on
// every query set fewer expansions in all than without. Mutation checked (it was the first
// version): the symmetric bound |d(l, t) - d(l, n)| on the weighted grids, whose eq. (1) edges
// cost differently each way, gives costs up to 35 above Dijkstra's on the walled grids.
TEST(AStarOptimality, LandmarksKeepCostsOptimalWithFewerExpansions) {
  for (const double density : {0.05, 0.2, 0.35}) {
    for (const int n : {40, 280}) {
      SCOPED_TRACE("density " + std::to_string(density) + ", n " + std::to_string(n));
      const auto wg = uniform_random_grid(n, density, static_cast<uint64_t>(100 * density) + n);
      const int q = n == 40 ? 150 : 20;
      expect_optimal(wg, q, 31, 1.0, true, 8);
      expect_optimal(wg, q, 37, 0.99, true, 8);
      std::size_t with = 0, without = 0;
      expect_optimal(wg, q, 41, 1.0, false, 8, &with);
      expect_optimal(wg, q, 41, 1.0, false, 0, &without);
      EXPECT_LT(with, without) << "plain A*: " << with << " expansions with landmarks, " << without << " without";
    }
  }
  for (uint64_t seed : {21, 22}) {
    SCOPED_TRACE("walled grid, seed " + std::to_string(seed));
    const auto walled = walled_grid(50, seed);
    expect_optimal(walled, 100, seed, 1.0, true, 8);
    expect_optimal(walled, 60, seed + 100, 0.99, true, 8);
    std::size_t with = 0, without = 0;
    expect_optimal(walled, 100, seed, 1.0, true, 8, &with);
    expect_optimal(walled, 100, seed, 1.0, true, 0, &without);
    EXPECT_LT(with, without) << with << " expansions with landmarks, " << without << " without";
  }
  const auto banded = banded_grid(280, 6);  // radix heap
  expect_optimal(banded, 20, 43, 1.0, true, 8);
}

// Landmarks hold for the grid they were built on: an r_s step (update) drops them, and the
// plans stay those of a planner built on the changed grid.
TEST(AStarOptimality, AnUpdateDropsTheLandmarks) {
  const auto m = core::ObstacleMap::from_segments({{{0, 3}, {2.15, 3}}, {{2.85, 3}, {5, 3}}},
                                                  core::Bounds{{0, 0}, {5, 6}}, 0.05, true);
  core::TravelWeightParams p;
  core::WeightGrid wg(m, p, core::RsMode::InfluencedByRs, p.r_i);
  core::AStarPlanner planner(wg);
  planner.build_landmarks(8);
  ASSERT_EQ(planner.landmark_count(), 8);
  const auto changed = wg.set_r_s(p.r_o);
  ASSERT_FALSE(changed.empty());
  planner.update(changed);
  EXPECT_EQ(planner.landmark_count(), 0);
  core::AStarPlanner rebuilt(wg);
  const auto a = planner.plan(core::Vec2(1.0, 1.0), core::Vec2(4.0, 5.0));
  const auto b = rebuilt.plan(core::Vec2(1.0, 1.0), core::Vec2(4.0, 5.0));
  EXPECT_EQ(a.status, b.status);
  EXPECT_NEAR(a.cost, b.cost, 1e-9 * b.cost);
}
