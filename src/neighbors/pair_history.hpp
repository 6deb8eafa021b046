#pragma once
// Per-pair history (tangential spring, bond state, ...) keyed by the global-id pair
// (lower id, higher id), so it survives neighbor rebuilds, reordering and migration
// (ARCHITECTURE "Data"). A contact model keeps its per-pair arrays aligned with the PairList;
// after each rebuild it calls PairHistory::remap, which carries every value of a pair that is
// still listed to its new position and starts new pairs at zero.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include "elements/element_store.hpp"
#include "neighbors/pair_list.hpp"

namespace floes {

/// The id pair of a listed pair, lower id first.
struct PairKey {
  std::int64_t lo, hi;
  friend bool operator<(const PairKey& a, const PairKey& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
  }
  friend bool operator==(const PairKey& a, const PairKey& b) { return a.lo == b.lo && a.hi == b.hi; }
};

class PairHistory {
 public:
  /// Start tracking: record the keys of the current list (arrays are assumed fresh and aligned
  /// with it). Equivalent to remap with no arrays.
  void reset(const ElementStore& elements, const PairList& pairs);

  /// The list was rebuilt (elements possibly reordered): compute the new keys from the store's
  /// ids, match them to the previous list's keys (sorted merge) and move every array in
  /// `arrays` (each sized to the previous list) to the new list order; values of pairs not
  /// listed before become zero. Afterwards each array has pairs.size() entries.
  /// `odd_arrays` hold values that change sign when i and j swap (e.g. the tangential spring,
  /// a vector from j's to i's contact point): they are negated where the pair's orientation
  /// (which of the two ids is i) differs between the two lists.
  void remap(const ElementStore& elements, const PairList& pairs,
             std::initializer_list<AlignedVector<double>*> arrays,
             std::initializer_list<AlignedVector<double>*> odd_arrays = {});

  /// For new pair k, its index in the previous list, or -1 when it is new (valid after remap).
  const std::vector<std::int64_t>& old_index() const { return old_index_; }
  /// The keys of the current list, in list order.
  const std::vector<PairKey>& keys() const { return keys_; }
  /// Number of pairs of the new list that were carried over from the previous list.
  std::size_t carried() const { return carried_; }

  /// The whole matching state, for an exact restart.
  struct State {
    std::vector<PairKey> keys;
    std::vector<char> flipped;
    std::vector<std::uint32_t> sorted;
    std::vector<std::int64_t> old_index;
    std::size_t carried = 0;
  };
  State state() const { return {keys_, flipped_, sorted_, old_index_, carried_}; }
  void restore(State s) {
    keys_ = std::move(s.keys);
    flipped_ = std::move(s.flipped);
    sorted_ = std::move(s.sorted);
    old_index_ = std::move(s.old_index);
    carried_ = s.carried;
  }

 private:
  void compute_keys(const ElementStore& elements, const PairList& pairs,
                    std::vector<PairKey>& keys, std::vector<std::uint32_t>& order,
                    std::vector<char>& flipped) const;

  std::vector<PairKey> keys_;           // current list order
  std::vector<char> flipped_;           // current list: id[i] > id[j]
  std::vector<std::uint32_t> sorted_;   // indices into keys_, sorted by key
  std::vector<std::int64_t> old_index_;
  std::size_t carried_ = 0;
};

}  // namespace floes
