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
  if (!sorted) {
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  }
}

void PairHistory::reset(const ElementStore& e, const PairList& pairs) {
  compute_keys(e, pairs, keys_, sorted_, flipped_);
  old_index_.assign(pairs.size(), -1);
  carried_ = 0;
}

void PairHistory::remap(const ElementStore& e, const PairList& pairs,
                        std::initializer_list<std::vector<double>*> arrays,
                        std::initializer_list<std::vector<double>*> odd_arrays) {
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
  std::vector<double> next;
  auto move = [&](std::vector<double>* v, bool odd) {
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
  for (std::vector<double>* v : arrays) move(v, false);
  for (std::vector<double>* v : odd_arrays) move(v, true);
  keys_.swap(keys);
  sorted_.swap(sorted);
  flipped_.swap(flipped);
}

}  // namespace floes
