#include "parallel/decomposition.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace floes {

std::vector<std::size_t> block_offsets(std::size_t n, int parts) {
  if (parts < 1) throw Error("parallel: block_offsets needs at least one part");
  std::vector<std::size_t> off(static_cast<std::size_t>(parts) + 1);
  const std::size_t p = static_cast<std::size_t>(parts);
  for (std::size_t r = 0; r <= p; ++r) off[r] = (n / p) * r + std::min(r, n % p);
  return off;
}

int block_of(const std::vector<std::size_t>& off, std::size_t k) {
  // the last offset <= k (empty blocks share their offset with the next one)
  return static_cast<int>(std::upper_bound(off.begin(), off.end(), k) - off.begin()) - 1;
}

std::vector<std::size_t> weighted_block_offsets(const std::vector<double>& w, int parts) {
  if (parts < 1) throw Error("parallel: weighted_block_offsets needs at least one part");
  // Equal shares: block r ends where total * (r + 1) / parts is reached.
  return weighted_block_offsets(w, std::vector<double>(static_cast<std::size_t>(parts), 1.0));
}

std::vector<std::size_t> weighted_block_offsets(const std::vector<double>& w,
                                                std::span<const double> share) {
  const std::size_t n = w.size(), p = share.size();
  if (p < 1) throw Error("parallel: weighted_block_offsets needs at least one share");
  double sum = 0;
  for (double v : share) {
    if (!(v > 0) || !std::isfinite(v))
      throw Error("parallel: weighted_block_offsets needs positive finite shares");
    sum += v;
  }
  double total = 0;
  for (double v : w) total += v;
  if (!(total > 0)) return block_offsets(n, static_cast<int>(p));
  // Block r (< p - 1) ends after the first item at which the cumulative weight reaches
  // total * (share[0] + ... + share[r]) / sum.
  std::vector<std::size_t> off(p + 1, n);
  off[0] = 0;
  double acc = 0, upto = share[0], end = total * upto / sum;
  std::size_t r = 1;
  for (std::size_t k = 0; k < n && r < p; ++k) {
    acc += w[k];
    while (r < p && acc >= end) {
      off[r++] = k + 1;
      if (r < p) end = total * (upto += share[r - 1]) / sum;
    }
  }
  return off;
}

double block_imbalance(const std::vector<double>& w, const std::vector<std::size_t>& off) {
  const std::size_t p = off.size() - 1;
  double total = 0, worst = 0;
  for (std::size_t r = 0; r < p; ++r) {
    double s = 0;
    for (std::size_t k = off[r]; k < off[r + 1]; ++k) s += w[k];
    total += s;
    worst = std::max(worst, s);
  }
  return total > 0 ? worst / (total / static_cast<double>(p)) : 1.0;
}

std::size_t balance_span_start(std::span<const std::vector<double>> history) {
  if (history.size() <= static_cast<std::size_t>(kSpanChecks)) return 0;
  const std::vector<double>& now = history.back();
  for (std::size_t c = history.size() - 1 - kSpanChecks; c > 0; --c) {
    const std::vector<double>& then = history[c];
    if (then.size() != now.size()) return 0;
    bool long_enough = true;
    for (std::size_t r = 0; r < now.size(); ++r)
      long_enough = long_enough && now[r] - then[r] >= kMinBusySeconds;
    if (long_enough) return c;
  }
  return 0;
}

BalanceVerdict balance_verdict(std::span<const double> busy, double reopen, std::int64_t substeps,
                               int substeps_left, int leader_last) {
  BalanceVerdict v;
  if (busy.empty() || substeps <= 0) return v;
  double mx = busy[0], mn = busy[0], sum = 0;
  int slowest = 0;
  for (std::size_t r = 0; r < busy.size(); ++r) {
    if (busy[r] > mx) mx = busy[r], slowest = static_cast<int>(r);
    mn = std::min(mn, busy[r]);
    sum += busy[r];
  }
  const double mean = sum / static_cast<double>(busy.size());
  const bool lead = mx > (1.0 + kLeadFraction) * mean;
  v.slowest = slowest;
  v.lead = mean > 0 ? mx / mean - 1.0 : 0.0;
  v.leader = lead ? slowest : -1;
  if (!lead || mn < kMinBusySeconds) return v;
  v.loss = (mx - mean) / static_cast<double>(substeps) * substeps_left;
  v.rebalance = (leader_last == slowest && v.loss > kRebalanceGain * reopen) ||
                v.loss > kRebalanceAtOnce * reopen;
  return v;
}

}  // namespace floes
