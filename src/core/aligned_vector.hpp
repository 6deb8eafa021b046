#pragma once
// AlignedVector: a std::vector whose storage starts on a 64-byte boundary (a cache line, and
// one AVX-512 vector). The element store's fields, the pair list and the hooke contact's
// per-pair arrays use it. The allocator's own alignment is 16 bytes, so each array of a run
// started at its own offset within a cache line, and the P1 pair loop at 1M elements ran
// about 10 % slower than with every array aligned (docs/results/mpi.md, "Cache-line aligned
// arrays").
//
// Blocks of kHugeBlockBytes or more are mapped on their own, aligned to a 2 MiB page, and
// advised as transparent huge pages (Linux; where the kernel lets a process ask, i.e. THP
// "madvise" or "always"). Filling fresh 4 KiB pages cost ~20 us a page on a virtual machine:
// the first opening of a decomposed window at 1M elements took 0.9-1.4 s, and 0.5-0.6 s with
// huge pages (docs/results/mpi.md, "Huge pages for the large arrays").
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace floes {

inline constexpr std::size_t kCacheLine = 64;
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
inline constexpr std::size_t kHugeBlockBytes = std::size_t{4} << 20;

namespace detail {
/// A block of `bytes` (>= kHugeBlockBytes) on a huge-page boundary, advised for huge pages;
/// throws std::bad_alloc when the system has no memory for it.
void* allocate_huge(std::size_t bytes);
/// Returns a block of allocate_huge(bytes) to the system.
void deallocate_huge(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() noexcept = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHugeBlockBytes) return static_cast<T*>(detail::allocate_huge(bytes));
    return static_cast<T*>(::operator new (bytes, std::align_val_t{kCacheLine}));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHugeBlockBytes)
      detail::deallocate_huge(p, bytes);
    else
      ::operator delete (p, std::align_val_t{kCacheLine});
  }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

/// How many of the n doubles from p come before the next cache line (0 when p is on one or is
/// not 8-byte aligned). A sweep over a range that starts inside an aligned array (a rank's
/// owned block starts after its ghosts) runs this head on its own, so that its vector loop
/// reads whole lines: started 8 bytes into a line, the kick and drift sweep over 500k
/// elements took ~50 % longer (docs/results/mpi.md, "Sweeps from a cache line").
inline std::size_t doubles_to_line(const double* p, std::size_t n) noexcept {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  if (a % sizeof(double) != 0) return 0;
  const std::size_t head = (kCacheLine - a % kCacheLine) % kCacheLine / sizeof(double);
  return head < n ? head : n;
}

/// A plain std::vector copy (restart bundles and test records hold plain vectors).
template <class T>
std::vector<T> to_std_vector(const AlignedVector<T>& a) {
  return std::vector<T>(a.begin(), a.end());
}

}  // namespace floes
