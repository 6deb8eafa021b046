#include "parallel/decomposition.hpp"

#include <algorithm>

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
  const std::size_t n = w.size(), p = static_cast<std::size_t>(parts);
  double total = 0;
  for (double v : w) total += v;
  if (!(total > 0)) return block_offsets(n, parts);
  std::vector<std::size_t> off(p + 1, n);
  off[0] = 0;
  double acc = 0;
  std::size_t r = 1;
  for (std::size_t k = 0; k < n && r < p; ++k) {
    acc += w[k];
    while (r < p && acc >= total * static_cast<double>(r) / static_cast<double>(p))
      off[r++] = k + 1;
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

}  // namespace floes
