// The A* open list, two ways (AStarPlanner picks by grid size). Both hold (f, node) entries
// with lazy deletion: a node pushed again with a better f leaves its old entry behind, which
// the search skips when it pops it closed.
//  - QuaternaryHeap: a 4-ary min-heap. Half the depth of a binary heap, and the four children
//    of a node share a cache line; the better choice while the open list is small.
//  - RadixHeap: a monotone priority queue (pops never go below the last popped key, which A*
//    with a consistent heuristic guarantees). Keys are the bit patterns of the non-negative
//    doubles f (their order is the numbers' order) without the 12 lowest mantissa bits, so
//    keys within about 2^-40 of each other (relative) are popped in LIFO order: the same slack
//    the planner already allows among ties. A push goes to the bucket of the highest bit in
//    which its key differs from the last popped one (O(1)); a pop from an empty bucket 0
//    redistributes the lowest non-empty bucket. Each entry moves down at most 52 times, in
//    practice a few: on large searches this is 2x faster than any heap here.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace bilateral::core {

struct OpenEntry {
  double f;
  int32_t node;
};

class QuaternaryHeap {
 public:
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  // Fields are written one by one, never as a freshly built 16-byte struct: copying such a
  // struct right after its two smaller stores defeats store-to-load forwarding (measured on
  // the Fig. 4 grid: 34 -> 29 us per query).
  void push(double f, int32_t node) {
    std::size_t i = heap_.size();
    heap_.emplace_back();
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(heap_[parent].f > f)) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i].f = f;
    heap_[i].node = node;
  }
  OpenEntry pop() {  // the entry of least f; the heap must not be empty
    const OpenEntry top = heap_.front();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    while (true) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (heap_[c].f < heap_[best].f) best = c;
      }
      if (!(heap_[best].f < last.f)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = last;
    return top;
  }

 private:
  std::vector<OpenEntry> heap_;
};

class RadixHeap {
 public:
  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    size_ = 0;
  }
  bool empty() const { return size_ == 0; }
  void push(double f, int32_t node) {
    uint64_t k = key(f);
    if (k < last_) k = last_;  // rounding may put f a hair below the last pop: same bucket as it
    std::vector<OpenEntry>& b = buckets_[bucket(k)];
    b.emplace_back();
    b.back().f = f;
    b.back().node = node;
    ++size_;
  }
  OpenEntry pop() {  // the entry of least key; must not be empty
    if (buckets_[0].empty()) {
      int i = 1;
      while (buckets_[i].empty()) ++i;
      std::vector<OpenEntry>& b = buckets_[i];
      uint64_t least = ~uint64_t{0};
      for (const OpenEntry& e : b) {
        const uint64_t k = key(e.f);
        if (k < least) least = k;
      }
      last_ = least;
      for (const OpenEntry& e : b) {
        const uint64_t k = key(e.f);
        buckets_[bucket(k < least ? least : k)].push_back(e);
      }
      b.clear();
    }
    const OpenEntry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

 private:
  static uint64_t key(double f) {
    uint64_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits >> 12;
  }
  int bucket(uint64_t k) const { return k == last_ ? 0 : 64 - __builtin_clzll(k ^ last_); }
  std::vector<OpenEntry> buckets_[65];
  uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace bilateral::core
