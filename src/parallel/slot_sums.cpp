#include "parallel/slot_sums.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "parallel/comm.hpp"

namespace floes {

void SlotSums::reset(std::size_t slots, const std::vector<double>& bounds) {
  slots_ = slots;
  low_.assign(bounds.size(), 0);
  scale_.clear();
  acc_.assign(kWords * slots * bounds.size(), 0);
  count_ = 0;
  for (std::size_t g = 0; g < bounds.size(); ++g) {
    const double b = bounds[g];
    if (!(b >= 0.0) || !std::isfinite(b))
      throw Error("slot sums: the bound of group " + std::to_string(g) +
                  " must be finite and >= 0, got " + std::to_string(b));
    int e = 0;
    if (b > 0.0) std::frexp(b, &e);  // b < 2^e
    // The window's last bit: 96 bits below the bound, and never below the smallest subnormal.
    low_[g] = std::max(e - 96, -1074);
    for (int k = 0; k < kLimbs; ++k) scale_.push_back(std::ldexp(1.0, low_[g] + 32 * k));
  }
}

void SlotSums::counted(std::size_t additions) {
  if (additions >= (std::size_t{1} << 30))
    throw Error("slot sums: more than 2^30 additions booked at once");
  count_ += static_cast<std::int64_t>(additions);
  if (count_ >= (std::int64_t{1} << 30)) normalize();
}

void SlotSums::above_bound() {
  throw Error("slot sums: a value above its group's bound was added (the bound must be at "
              "least the largest magnitude added to the group, on every rank)");
}

void SlotSums::normalize() {
  for (std::size_t q = 0; q < acc_.size(); q += kWords) limbs::carry(acc_.data() + q, kLimbs);
  count_ = 0;
}

void SlotSums::allreduce(const Comm& comm) {
  normalize();  // limbs below 2^32: the sum over 2^31 ranks cannot overflow
  comm.sum(acc_.data(), acc_.size());
  normalize();
}

double SlotSums::value(std::size_t group, std::size_t slot) const {
  const std::int64_t* a = acc_.data() + kWords * (group * slots_ + slot);
  if (a[kLimbs] != 0) return std::numeric_limits<double>::quiet_NaN();
  std::int64_t l[kLimbs];
  std::copy(a, a + kLimbs, l);
  limbs::carry(l, kLimbs);
  const bool neg = l[kLimbs - 1] < 0;
  if (neg) {  // magnitude: negate and carry again
    for (std::int64_t& x : l) x = -x;
    limbs::carry(l, kLimbs);
  }
  // From the most significant limb down (the top limb may exceed 32 bits: it is added whole).
  const double* scale = scale_.data() + kLimbs * group;
  double r = 0.0;
  for (int k = kLimbs - 1; k >= 0; --k) r += static_cast<double>(l[k]) * scale[k];
  return neg ? -r : r;
}

}  // namespace floes
