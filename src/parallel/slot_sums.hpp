#pragma once
// Reproducible sums into many slots at once (the cells of a grid, for the element -> grid
// remap over the ranks' own elements). ExactSum covers every double but costs 66 limbs; a
// grid of slots needs less: the values added to one group of slots are bounded, |v| < 2^E
// with E the same on every rank (from a global max), so each slot keeps a fixed-point window
// of 4 limbs of 32 bits from 2^(E - 96) up (with 31 bits above 2^E for carries). A value is
// placed in the window exactly when it is at least 2^(E - 43) in magnitude; smaller values
// are rounded to the window's last bit 2^(E - 96) (half away from zero), a relative error of
// 2^-96 of the group's bound. Integer addition is associative, so every slot's sum — and the
// double it rounds to — is the same for any order of the additions and any split of the values
// over ranks. Non-finite values make their slot NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel/limbs.hpp"

namespace floes {

class Comm;

class SlotSums {
 public:
  static constexpr int kLimbs = 4;
  static constexpr int kWords = kLimbs + 1;  // the limbs and a count of non-finite values
  /// groups x slots accumulators; values added to group g must satisfy |v| <= bounds[g], and
  /// bounds must be the same on every rank (Comm::max of the local bounds).
  SlotSums(std::size_t slots, const std::vector<double>& bounds) { reset(slots, bounds); }
  SlotSums() = default;
  /// Start again with every sum zero (the storage is kept: no allocation when it fits).
  void reset(std::size_t slots, const std::vector<double>& bounds);
  void add(std::size_t group, std::size_t slot, double v) {
    add_to(acc_.data() + kWords * (group * slots_ + slot), low_[group], v);
    if (++count_ >= (std::int64_t{1} << 30)) normalize();
  }
  /// For hot loops: the words of group g's first slot (slot s at + kWords s) and the
  /// exponent of its last bit; add_to() adds there without counting, and counted(n) then
  /// books n such additions (at most 2^30 between two calls).
  std::int64_t* group_words(std::size_t group) { return acc_.data() + kWords * group * slots_; }
  int group_low(std::size_t group) const { return low_[group]; }
  void counted(std::size_t additions);
  static void add_to(std::int64_t* a, int low, double v) {
    if (v == 0.0) return;
    std::uint64_t m;
    int e;
    bool neg;
    if (!limbs::decompose(v, m, e, neg)) [[unlikely]] {  // inf or NaN
      ++a[kLimbs];
      return;
    }
    int shift = e - low;           // position of m's lowest bit in the window
    if (shift < 0) [[unlikely]] {  // below the window: round to its last bit, half away from 0
      const int d = -shift;
      if (d > 54) return;  // m 2^-d < 2^53 2^-55: rounds to 0
      m = (m + (std::uint64_t{1} << (d - 1))) >> d;
      shift = 0;
    }
    if (shift > 43) [[unlikely]]  // |v| <= bound keeps the three limbs in the window
      above_bound();
    limbs::add_at(a, m, neg, shift);
  }
  /// Every rank's accumulators summed (exactly); every rank then holds the same sums.
  void allreduce(const Comm& comm);
  /// Carry every sum into canonical limbs (the lower ones in [0, 2^32)); the value is kept.
  void normalize();
  /// The kWords words of one sum, to hand to another rank (normalize() first), and the exact
  /// addition of such words received for the same group and slot.
  const std::int64_t* words(std::size_t group, std::size_t slot) const {
    return acc_.data() + kWords * (group * slots_ + slot);
  }
  void add_words(std::size_t group, std::size_t slot, const std::int64_t* w) {
    std::int64_t* a = acc_.data() + kWords * (group * slots_ + slot);
    for (int k = 0; k < kWords; ++k) a[k] += w[k];
    if (++count_ >= (std::int64_t{1} << 30)) normalize();
  }
  /// The sum of slot `slot` of group `group`, rounded to a double (deterministic, within one
  /// ulp of the window's exact value); NaN when a non-finite value was added.
  double value(std::size_t group, std::size_t slot) const;

 private:
  [[noreturn]] static void above_bound();
  std::size_t slots_ = 0;
  std::vector<int> low_;         // per group: the exponent of the window's last bit
  std::vector<double> scale_;    // per group and limb: 2^(low + 32 k)
  std::vector<std::int64_t> acc_;
  std::int64_t count_ = 0;
};

}  // namespace floes
