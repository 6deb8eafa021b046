#pragma once
// The key of a pair (contact or bond) by global ids, lower id first (ARCHITECTURE "Data"), so
// per-pair state survives neighbor rebuilds, element reordering and migration.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>

namespace floes {

struct IdPair {
  std::int64_t lo = -1, hi = -1;
  IdPair() = default;
  IdPair(std::int64_t a, std::int64_t b) : lo(a < b ? a : b), hi(a < b ? b : a) {}
  bool operator==(const IdPair&) const = default;
};

struct IdPairHash {
  std::size_t operator()(const IdPair& p) const noexcept {
    // splitmix64 of the combined ids
    std::uint64_t z = static_cast<std::uint64_t>(p.lo) * 0x9E3779B97F4A7C15ull ^
                      (static_cast<std::uint64_t>(p.hi) + 0x632BE59BD9B4E019ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(z ^ (z >> 31));
  }
};

}  // namespace floes
