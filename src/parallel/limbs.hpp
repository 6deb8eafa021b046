#pragma once
// The integer arithmetic that ExactSum and SlotSums share: a double read from its bits as
// ±m 2^e, the exact addition of ±m 2^bit into 32-bit limbs held in int64 (carry-free for 2^31
// additions), and the carry that makes limbs canonical.
#include <cstdint>
#include <cstring>

namespace floes::limbs {

constexpr std::int64_t kMask = 0xFFFFFFFFll;

/// v = ±m 2^e: m < 2^53 the significand (the implicit bit set unless v is subnormal), e the
/// exponent of its lowest bit (>= -1074); m = 0 for ±0. False for inf and NaN.
inline bool decompose(double v, std::uint64_t& m, int& e, bool& negative) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  const int biased = static_cast<int>((b >> 52) & 0x7FF);
  if (biased == 0x7FF) return false;
  const std::uint64_t frac = b & ((std::uint64_t{1} << 52) - 1);
  m = biased == 0 ? frac : (frac | (std::uint64_t{1} << 52));
  e = (biased == 0 ? 1 : biased) - 1075;
  negative = (b >> 63) != 0;
  return true;
}

/// l += ±m 2^bit, with bit >= 0 counted from the lowest bit of l[0] and m < 2^53: m 2^(bit
/// mod 32) spans up to 84 bits, so limbs bit/32 .. bit/32 + 2 change (they must exist).
/// Branch-free: (m >> 1) >> (63 - s) is m >> (64 - s), and 0 for s = 0.
inline void add_at(std::int64_t* l, std::uint64_t m, bool negative, int bit) {
  const int k = bit >> 5, s = bit & 31;
  const std::int64_t sg = negative ? -1 : 1;
  const auto mask = static_cast<std::uint64_t>(kMask);
  l[k] += sg * static_cast<std::int64_t>((m << s) & mask);
  l[k + 1] += sg * static_cast<std::int64_t>((m >> (32 - s)) & mask);
  l[k + 2] += sg * static_cast<std::int64_t>((m >> 1) >> (63 - s));
}

/// Canonical limbs: l[0 .. n-2] in [0, 2^32), the top one keeps the sign; the value is kept.
inline void carry(std::int64_t* l, int n) {
  std::int64_t c = 0;
  for (int k = 0; k < n - 1; ++k) {
    const std::int64_t v = l[k] + c;
    c = v >> 32;  // floor division by 2^32 (arithmetic shift)
    l[k] = v & kMask;
  }
  l[n - 1] += c;
}

}  // namespace floes::limbs
