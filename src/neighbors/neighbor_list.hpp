#pragma once
// Cell list + Verlet half pair list with skin (ARCHITECTURE "Data", issue 2).
//
// A pair (a, b) is listed when |x_a - x_b| < r_a + r_b + skin (nearest periodic image), so
// the list stays complete while no element has moved more than skin / 2 since the build:
// two elements then approach by at most skin. Fixed-fixed pairs are never listed.
//
// Layout of the PairList produced here:
//  * each pair has i[k] < j[k] (local index); the image shift is added to x_j, y_j. Kernels
//    must give the same pair force whichever element is i (hooke does so bit for bit), and
//    history that is odd under i <-> j (a spring vector) is flipped by PairHistory::remap
//    when the orientation of an id pair changes after reordering;
//  * pairs without an image shift come first, sorted by (i, j); then the pairs that cross a
//    periodic side (PairList::shifted_begin), sorted by (i, j);
//  * at each build, positions are first wrapped into the domain along periodic directions
//    (only here: between builds a position may leave the domain by up to skin / 2, and the
//    stored image shifts stay valid because no position jumps by a period);
//  * then the elements are first reordered along a Morton (Z-order) curve of their
//    cell so that neighbors are near in memory; the permutation is applied to every field of
//    the ElementStore through ElementStore::reorder and is returned to the caller.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/aligned_vector.hpp"
#include "core/domain.hpp"
#include "elements/element_store.hpp"
#include "neighbors/pair_list.hpp"

namespace floes {

struct NeighborParams {
  double skin = 0.0;     // Verlet skin added to r_i + r_j, m (> 0)
  bool reorder = true;   // reorder elements along a Morton curve at each build
};

/// The pair search of a build shared by the ranks of a parallel run: each rank searches the
/// partners of its block [begin, end) of the (reordered) elements, the blocks in rank order
/// covering them all (block_offsets), and `concat` puts every rank's bytes one after the other
/// in rank order into `all` (an allgatherv; `all` is kept between builds). Every rank gets the
/// list of a serial build, bit for bit.
struct PairSearchSplit {
  std::size_t begin = 0, end = 0;
  std::function<void(const std::vector<char>& mine, AlignedVector<char>& all,
                     std::vector<std::size_t>& counts)>
      concat;
};

class NeighborList {
 public:
  explicit NeighborList(NeighborParams params = {});

  /// Wrap periodic positions, reorder the elements (if params.reorder), rebuild the pair list.
  /// Returns the permutation applied to the store (new element k = old element perm[k]);
  /// the identity when reorder is off. Throws floes::Error when a periodic length is shorter
  /// than twice the largest cutoff (the nearest image would not be unique).
  /// With `split`, the search is shared by the ranks (every rank must call build).
  const std::vector<std::size_t>& build(ElementStore& elements, const Domain& domain,
                                        const PairSearchSplit* split = nullptr);

  /// True only when some element moved more than skin / 2 since the last build (exact test on
  /// the stored build positions, minimum image in periodic directions). Also true before the
  /// first build and when the element count changed.
  bool needs_rebuild(const ElementStore& elements, const Domain& domain) const;

  /// Same answer, cheaper: the caller states that no element moved more than
  /// step_displacement (m) since the previous call (e.g. dt * max |v| from the drift). The
  /// bounds are summed and the exact test runs only once their sum exceeds skin / 2.
  bool needs_rebuild(const ElementStore& elements, const Domain& domain,
                     double step_displacement);

  /// The same decision in a parallel window: `local` holds this rank's elements (full index
  /// full_index[k] of local element k), [begin, end) are the ones it owns, step_displacement
  /// is already the maximum over the ranks and global_max(v) returns the maximum of v over
  /// the ranks. Every rank gets the serial answer.
  bool needs_rebuild(const ElementStore& local, const Domain& domain, double step_displacement,
                     const std::vector<std::uint32_t>& full_index, std::size_t begin,
                     std::size_t end, const std::function<double(double)>& global_max);

  /// True when the next needs_rebuild call is sure to answer false for any step displacement
  /// up to max_step (m): the list is built and the displacement bound has room for max_step.
  /// A caller can then start work on the current pairs before the step's displacement is known.
  bool keeps_list(double max_step) const {
    return built_ && bound_ + max_step <= 0.5 * params_.skin;
  }

  const PairList& pairs() const { return pairs_; }
  const NeighborParams& params() const { return params_; }
  /// Number of builds so far.
  std::size_t builds() const { return builds_; }
  /// The permutation of the last build (new k = old perm[k]).
  const std::vector<std::size_t>& permutation() const { return perm_; }

  /// Everything a later needs_rebuild/build depends on, for an exact restart: the pair list,
  /// the build positions, the displacement bound and the counters.
  struct State {
    PairList pairs;
    std::vector<double> x0, y0;
    std::vector<std::size_t> perm;
    double bound = 0.0;
    std::size_t builds = 0;
    bool built = false;
  };
  State state() const { return {pairs_, x0_, y0_, perm_, bound_, builds_, built_}; }
  void restore(State s) {
    pairs_ = std::move(s.pairs);
    x0_ = std::move(s.x0);
    y0_ = std::move(s.y0);
    perm_ = std::move(s.perm);
    bound_ = s.bound;
    builds_ = s.builds;
    built_ = s.built;
  }

 private:
  double max_displacement2(const ElementStore& elements, const Domain& domain) const;
  // A split search: this rank's pairs out, every rank's in (rank order) in their place.
  void gather_search(const PairSearchSplit& split, bool periodic, std::vector<std::uint32_t>& pa,
                     std::vector<std::uint32_t>& pb, std::vector<double>& psx,
                     std::vector<double>& psy);

  NeighborParams params_;
  PairList pairs_;
  std::vector<double> x0_, y0_;  // positions at the last build
  std::vector<std::size_t> perm_;
  double bound_ = 0.0;           // summed displacement bound since the last exact test, m
  std::size_t builds_ = 0;
  bool built_ = false;
  std::vector<char> search_mine_;
  // a split search's pairs (kept: no new pages; the gathered ones on huge pages, comm.hpp)
  AlignedVector<char> search_all_;
};

/// All pairs within r_i + r_j + skin by an O(N^2) search, as (lower id, higher id) sorted;
/// for tests of the cell list.
std::vector<std::pair<std::int64_t, std::int64_t>> brute_force_pairs(const ElementStore& elements,
                                                                     const Domain& domain,
                                                                     double skin);

}  // namespace floes
