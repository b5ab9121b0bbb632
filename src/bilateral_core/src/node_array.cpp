#include "bilateral_core/node_array.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bilateral::core {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
std::size_t mapped_size(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
}  // namespace

void* allocate_node_array(std::size_t bytes, bool prefault) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kNodeArrayHugeBytes) {
    // Map one huge page more than needed, keep the 2 MiB-aligned part (a huge page must be
    // aligned), give the rest back.
    const std::size_t size = mapped_size(bytes);
    void* raw = mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > base) munmap(raw, aligned - base);
    const std::uintptr_t end = aligned + size, raw_end = base + size + kHugePage;
    if (raw_end > end) munmap(reinterpret_cast<void*>(end), raw_end - end);
    void* p = reinterpret_cast<void*>(aligned);
    madvise(p, size, MADV_HUGEPAGE);  // advice only: without huge pages the mapping works as is
    if (prefault) {
      volatile char* const c = static_cast<char*>(p);
      for (std::size_t at = 0; at < size; at += 4096) c[at] = 0;
    }
    return p;
  }
#endif
  void* p = std::calloc(bytes == 0 ? 1 : bytes, 1);
  if (!p) throw std::bad_alloc();
  return p;
}

void free_node_array(void* p, std::size_t bytes) noexcept {
  if (!p) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kNodeArrayHugeBytes) {
    munmap(p, mapped_size(bytes));
    return;
  }
#endif
  std::free(p);
}

}  // namespace bilateral::core
