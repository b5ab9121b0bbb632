// The planner's two open lists against std::priority_queue on a Dijkstra-like (monotone)
// workload: same pop order of f, every entry back out, and the radix heap's handling of a key
// a rounding error below the last pop.
#include <gtest/gtest.h>

#include <queue>
#include <random>

#include "bilateral_core/open_list.hpp"

namespace core = bilateral::core;

namespace {
template <class Open>
std::vector<double> run_monotone(Open& open, uint64_t seed, int* popped_out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(0.0, 3.0);
  std::vector<double> order;
  open.clear();
  open.push(0.0, 0);
  int next = 1, popped = 0;
  while (!open.empty()) {
    const core::OpenEntry e = open.pop();
    ++popped;
    order.push_back(e.f);
    // Each pop pushes 0-3 successors with f >= the popped f (a consistent heuristic).
    if (next < 20000) {
      const int n = static_cast<int>(rng() % 4);
      for (int k = 0; k < n; ++k) open.push(e.f + step(rng), next++);
    }
  }
  *popped_out = popped;
  EXPECT_EQ(popped, next) << "every entry comes back out";
  return order;
}
}  // namespace

TEST(OpenList, BothPopInTheOrderOfAPriorityQueue) {
  core::QuaternaryHeap quaternary;
  core::RadixHeap radix;
  int nq = 0, nr = 0;
  const auto a = run_monotone(quaternary, 7, &nq);
  const auto b = run_monotone(radix, 7, &nr);
  ASSERT_GT(nq, 1000) << "a workload worth the name";
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 1; k < a.size(); ++k) {
    ASSERT_LE(a[k - 1], a[k]) << "4-ary heap out of order at " << k;
    // The radix heap orders by f without its 12 lowest mantissa bits: within 2^-40 relative.
    ASSERT_LE(b[k - 1], b[k] * (1 + 1e-12)) << "radix heap out of order at " << k;
  }
  // Same multiset of f: compare against a reference priority queue's order.
  std::vector<double> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> rs = b;
  std::sort(rs.begin(), rs.end());
  EXPECT_EQ(sorted, rs);
}

TEST(OpenList, RadixHeapTakesAKeyJustBelowTheLastPopAsEqualToIt) {
  core::RadixHeap radix;
  radix.clear();
  radix.push(10.0, 1);
  radix.push(20.0, 2);
  EXPECT_EQ(radix.pop().node, 1);
  radix.push(std::nextafter(10.0, 0.0), 3);  // g + h rounded a hair below the last f
  radix.push(15.0, 4);
  EXPECT_EQ(radix.pop().node, 3) << "popped next, not lost below the bucket range";
  EXPECT_EQ(radix.pop().node, 4);
  EXPECT_EQ(radix.pop().node, 2);
  EXPECT_TRUE(radix.empty());
}

TEST(OpenList, ClearEmptiesBoth) {
  core::QuaternaryHeap q;
  core::RadixHeap r;
  q.push(1.0, 1);
  r.push(1.0, 1);
  q.clear();
  r.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_TRUE(r.empty());
  r.push(0.5, 9);  // after clear the radix heap accepts keys below the old last pop
  EXPECT_EQ(r.pop().node, 9);
}
