#include "neighbors/pair_history.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace floes {

void PairHistory::compute_keys(const ElementStore& e, const PairList& pairs,
                               std::vector<PairKey>& keys,
                               std::vector<std::uint32_t>& order,
                               std::vector<char>& flipped) const {
  const std::size_t np = pairs.size();
  keys.resize(np);
  flipped.resize(np);
  bool sorted = true;
  for (std::size_t k = 0; k < np; ++k) {
    const std::int64_t a = e.id[pairs.i[k]], b = e.id[pairs.j[k]];
    keys[k] = a < b ? PairKey{a, b} : PairKey{b, a};
    flipped[k] = a > b;
    if (k > 0 && keys[k] < keys[k - 1]) sorted = false;
  }
  order.resize(np);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  if (sorted || np == 0) return;
  // Keys are unique, so any correct sort gives the same order. When the lower ids are
  // non-negative and not much more than the pair count (ids are never reused, but dense in
  // practice), a counting sort by the lower id followed by an insertion sort of each group by
  // the higher id (about three pairs per element) is linear; otherwise a comparison sort.
  std::int64_t lo_min = keys[0].lo, lo_max = keys[0].lo;
  for (const PairKey& k : keys) {
    lo_min = std::min(lo_min, k.lo);
    lo_max = std::max(lo_max, k.lo);
  }
  const std::int64_t dense_limit = 8 * static_cast<std::int64_t>(np) + 4096;
  if (lo_min < 0 || lo_max >= dense_limit) {
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    return;
  }
  const std::size_t nb = static_cast<std::size_t>(lo_max) + 1;
  std::vector<std::uint32_t> start(nb + 1, 0);
  for (const PairKey& k : keys) ++start[static_cast<std::size_t>(k.lo) + 1];
  for (std::size_t b = 0; b < nb; ++b) start[b + 1] += start[b];
  for (std::size_t k = 0; k < np; ++k) {
    order[start[static_cast<std::size_t>(keys[k].lo)]++] = static_cast<std::uint32_t>(k);
  }
  // Now start[b] is the end of group b (the begin of group b + 1).
  std::size_t begin = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t end = start[b];
    for (std::size_t q = begin + 1; q < end; ++q) {
      const std::uint32_t v = order[q];
      const std::int64_t hi = keys[v].hi;
      std::size_t r = q;
      for (; r > begin && keys[order[r - 1]].hi > hi; --r) order[r] = order[r - 1];
      order[r] = v;
    }
    begin = end;
  }
}

void PairHistory::reset(const ElementStore& e, const PairList& pairs) {
  compute_keys(e, pairs, keys_, sorted_, flipped_);
  old_index_.assign(pairs.size(), -1);
  carried_ = 0;
}

void PairHistory::remap(const ElementStore& e, const PairList& pairs,
                        std::initializer_list<AlignedVector<double>*> arrays,
                        std::initializer_list<AlignedVector<double>*> odd_arrays) {
  std::vector<PairKey> keys;
  std::vector<std::uint32_t> sorted;
  std::vector<char> flipped;
  compute_keys(e, pairs, keys, sorted, flipped);
  const std::size_t np = keys.size();
  old_index_.assign(np, -1);
  carried_ = 0;
  // Sorted merge of the old and new key sets.
  std::size_t a = 0, b = 0;
  while (a < sorted_.size() && b < np) {
    const PairKey& ko = keys_[sorted_[a]];
    const PairKey& kn = keys[sorted[b]];
    if (ko < kn) {
      ++a;
    } else if (kn < ko) {
      ++b;
    } else {
      old_index_[sorted[b]] = sorted_[a];
      ++carried_;
      ++a;
      ++b;
    }
  }
  AlignedVector<double> next;
  auto move = [&](AlignedVector<double>* v, bool odd) {
    if (v->size() != keys_.size()) {
      throw std::logic_error("PairHistory::remap: array not aligned with the previous pair list");
    }
    next.assign(np, 0.0);
    for (std::size_t k = 0; k < np; ++k) {
      if (old_index_[k] < 0) continue;
      const std::size_t o = static_cast<std::size_t>(old_index_[k]);
      const double val = (*v)[o];
      next[k] = odd && flipped[k] != flipped_[o] ? -val : val;
    }
    v->swap(next);
  };
  for (AlignedVector<double>* v : arrays) move(v, false);
  for (AlignedVector<double>* v : odd_arrays) move(v, true);
  keys_.swap(keys);
  sorted_.swap(sorted);
  flipped_.swap(flipped);
}

}  // namespace floes
