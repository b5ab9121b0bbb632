// Memory for the per-node arrays of a grid (the weight grid's, the planner's): large ones are
// mapped in 2 MiB blocks and, on Linux, advised to use transparent huge pages.
// Why: a new map's set-up writes every node's entries once, and on the machines measured here
// (a paravirtualised VM) each first touch of a 4 KiB page costs about 8 us: the 1 cm door room's
// weight grid and planner (about 10 MB) spent 25 of their 30 ms from the map to the first path
// in page faults. With huge pages the same memory costs a fault per 2 MiB (docs/performance.md).
// Where the kernel has no huge pages (or THP is off) the advice is ignored: plain pages, as before.
// Each such array is mapped in whole 2 MiB pages (at most 2 MiB more than it needs).
#pragma once
#include <cstddef>
#include <new>
#include <vector>

namespace bilateral::core {

// Zero-filled memory of at least `bytes`: from the allocator below kNodeArrayHugeBytes, else
// mapped with the huge-page advice. prefault: every page is touched here, once, so that later
// writes never fault (the search state: a search at control rate must not wait for the kernel
// to find and clear a huge page; measured, bench_planner's re-plan p99 rose from 9 to 20 ms
// without it). Otherwise the pages are the kernel's on first touch.
void* allocate_node_array(std::size_t bytes, bool prefault = false);
void free_node_array(void* p, std::size_t bytes) noexcept;
inline constexpr std::size_t kNodeArrayHugeBytes = std::size_t{1} << 20;

template <class T>
struct NodeArrayAllocator {
  using value_type = T;
  NodeArrayAllocator() = default;
  template <class U>
  NodeArrayAllocator(const NodeArrayAllocator<U>&) {}  // NOLINT: rebinding, as std::allocator
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_node_array(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_node_array(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const NodeArrayAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const NodeArrayAllocator<U>&) const {
    return false;
  }
};

template <class T>
using NodeVector = std::vector<T, NodeArrayAllocator<T>>;

}  // namespace bilateral::core
