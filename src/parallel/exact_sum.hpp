#pragma once
// Reproducible global sums (ARCHITECTURE "Parallelism": budgets and diagnostics must not
// depend on the rank count). ExactSum accumulates doubles without rounding into a fixed-point
// integer "superaccumulator" covering every finite double (2^-1074 ... 2^1024): 66 limbs of
// 32 bits held in int64, so up to 2^31 additions need no carry. Integer addition is
// associative, so the accumulated value, and the double it rounds to, are the same for any
// order of the additions and any split of the values over ranks. The final conversion is
// deterministic and within one ulp of the exact sum (it is the exact sum, rounded, in most
// cases). Non-finite values are carried separately (any NaN, or +inf and -inf: NaN).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace floes {

class Comm;

class ExactSum {
 public:
  static constexpr int kLimbs = 66;  // 66 × 32 bits ≥ 1074 + 1024 + 53 + headroom
  void add(double v);
  void add(const double* v, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) add(v[k]);
  }
  /// Exact sum of both accumulators.
  void merge(const ExactSum& other);
  /// Sum over the ranks of comm (every rank gets the same accumulator).
  void allreduce(const Comm& comm);
  /// The accumulated value as a double (deterministic function of the exact sum).
  double value() const;
  /// The whole accumulator as integers (for restart files: a restarted sum continues exactly)
  /// and back; from_integers throws floes::Error for a vector of the wrong length.
  std::vector<std::int64_t> to_integers() const;
  static ExactSum from_integers(const std::vector<std::int64_t>& v);
  static constexpr std::size_t kIntegers = kLimbs + 4;

 private:
  void normalize();
  std::array<std::int64_t, kLimbs> limb_{};
  std::int64_t count_ = 0;  // additions since the last normalisation
  std::int64_t nan_ = 0, pinf_ = 0, ninf_ = 0;
};

/// Sum of v[0..n) over all ranks of comm, independent of the rank count and of the order.
double reproducible_sum(const Comm& comm, const double* v, std::size_t n);

}  // namespace floes
