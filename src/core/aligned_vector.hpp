#pragma once
// AlignedVector: a std::vector whose storage starts on a 64-byte boundary (a cache line, and
// one AVX-512 vector). The element store's fields, the pair list and the hooke contact's
// per-pair arrays use it. The allocator's own alignment is 16 bytes, so each array of a run
// started at its own offset within a cache line, and the P1 pair loop at 1M elements ran
// about 10 % slower than with every array aligned (docs/results/mpi.md, "Cache-line aligned
// arrays").
#include <cstddef>
#include <new>
#include <vector>

namespace floes {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() noexcept = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kCacheLine}));
  }
  void deallocate(T* p, std::size_t) noexcept {
    ::operator delete (p, std::align_val_t{kCacheLine});
  }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

/// A plain std::vector copy (restart bundles and test records hold plain vectors).
template <class T>
std::vector<T> to_std_vector(const AlignedVector<T>& a) {
  return std::vector<T>(a.begin(), a.end());
}

}  // namespace floes
