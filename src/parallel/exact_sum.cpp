#include "parallel/exact_sum.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "parallel/comm.hpp"
#include "parallel/limbs.hpp"

namespace floes {

namespace {
constexpr int kBias = 1074;  // bit 0 of limb 0 is 2^-1074, the smallest subnormal
}  // namespace

void ExactSum::add(double v) {
  std::uint64_t m;
  int e;
  bool neg;
  if (!limbs::decompose(v, m, e, neg)) {
    if (std::isnan(v))
      ++nan_;
    else if (v > 0)
      ++pinf_;
    else
      ++ninf_;
    return;
  }
  if (m == 0) return;  // ±0
  // Bit e + kBias of the accumulator; the largest double reaches limb 65, the last.
  limbs::add_at(limb_.data(), m, neg, e + kBias);
  if (++count_ >= (1ll << 30)) normalize();
}

void ExactSum::normalize() {
  limbs::carry(limb_.data(), kLimbs);
  count_ = 0;
}

std::vector<std::int64_t> ExactSum::to_integers() const {
  ExactSum a = *this;
  a.normalize();
  std::vector<std::int64_t> v(a.limb_.begin(), a.limb_.end());
  v.insert(v.end(), {a.count_, a.nan_, a.pinf_, a.ninf_});
  return v;
}

ExactSum ExactSum::from_integers(const std::vector<std::int64_t>& v) {
  if (v.size() != kIntegers)
    throw Error("exact sum: " + std::to_string(v.size()) + " integers, expected " +
                std::to_string(kIntegers));
  ExactSum a;
  for (int k = 0; k < kLimbs; ++k) a.limb_[k] = v[k];
  a.count_ = v[kLimbs];
  a.nan_ = v[kLimbs + 1];
  a.pinf_ = v[kLimbs + 2];
  a.ninf_ = v[kLimbs + 3];
  return a;
}

void ExactSum::merge(const ExactSum& o) {
  ExactSum b = o;
  b.normalize();
  normalize();
  for (int k = 0; k < kLimbs; ++k) limb_[k] += b.limb_[k];
  nan_ += o.nan_;
  pinf_ += o.pinf_;
  ninf_ += o.ninf_;
  normalize();
}

void ExactSum::allreduce(const Comm& comm) {
  normalize();  // each limb < 2^32 in magnitude: 2^31 ranks could not overflow the sum
  std::array<std::int64_t, kLimbs + 3> buf;
  for (int k = 0; k < kLimbs; ++k) buf[k] = limb_[k];
  buf[kLimbs] = nan_;
  buf[kLimbs + 1] = pinf_;
  buf[kLimbs + 2] = ninf_;
  comm.sum(buf.data(), buf.size());
  for (int k = 0; k < kLimbs; ++k) limb_[k] = buf[k];
  nan_ = buf[kLimbs];
  pinf_ = buf[kLimbs + 1];
  ninf_ = buf[kLimbs + 2];
  normalize();
}

double ExactSum::value() const {
  if (nan_ > 0 || (pinf_ > 0 && ninf_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (pinf_ > 0) return std::numeric_limits<double>::infinity();
  if (ninf_ > 0) return -std::numeric_limits<double>::infinity();
  ExactSum c = *this;
  c.normalize();
  bool neg = c.limb_[kLimbs - 1] < 0;
  if (neg) {  // magnitude: negate every limb and carry again
    for (auto& l : c.limb_) l = -l;
    c.normalize();
  }
  // All limbs now non-negative; add from the most significant limb down. The top four limbs
  // hold ≥ 97 significant bits; the rest changes the result by far less than 1 ulp.
  int top = kLimbs - 1;
  while (top >= 0 && c.limb_[top] == 0) --top;
  if (top < 0) return 0.0;
  double r = 0.0;
  for (int k = top; k >= 0 && k >= top - 3; --k) {
    r += std::ldexp(static_cast<double>(c.limb_[k]), 32 * k - kBias);
  }
  return neg ? -r : r;
}

double reproducible_sum(const Comm& comm, const double* v, std::size_t n) {
  ExactSum s;
  s.add(v, n);
  s.allreduce(comm);
  return s.value();
}

}  // namespace floes
