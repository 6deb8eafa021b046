#include "core/aligned_vector.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace floes::detail {

namespace {
std::size_t whole_pages(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
}  // namespace

#if defined(__linux__)

void* allocate_huge(std::size_t bytes) {
  const std::size_t len = whole_pages(bytes);
  if (len < bytes || len + kHugePage < len) throw std::bad_alloc();
  // Map one huge page more than needed, then return the unaligned head and the tail.
  void* m = mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                 -1, 0);
  if (m == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(m);
  const std::uintptr_t start = (base + kHugePage - 1) / kHugePage * kHugePage;
  const std::size_t head = start - base;  // < kHugePage, so the tail is never empty
  if (head) munmap(m, head);
  munmap(reinterpret_cast<void*>(start + len), kHugePage - head);
  void* p = reinterpret_cast<void*>(start);
  // Advice only: where THP is off ("never") the block keeps 4 KiB pages.
  madvise(p, len, MADV_HUGEPAGE);
  return p;
}

void deallocate_huge(void* p, std::size_t bytes) noexcept { munmap(p, whole_pages(bytes)); }

#else

void* allocate_huge(std::size_t bytes) {
  return ::operator new (whole_pages(bytes), std::align_val_t{kHugePage});
}

void deallocate_huge(void* p, std::size_t) noexcept {
  ::operator delete (p, std::align_val_t{kHugePage});
}

#endif

}  // namespace floes::detail
