#pragma once
// Pair forces in two passes around a halo message (model.cpp, decomposed dynamics): the pairs
// between two owned elements need no ghost, so a rank computes them while the ghosts' new
// positions travel, and only the pairs with a ghost wait for the message. Host jitter on one
// rank then no longer stalls the other at every sub-step: a rank that is late by less than the
// owned pass costs its neighbour nothing.
//
// Same bits as one pass. Each pair is evaluated once, by the same kernel. What must not
// change is the order in which each element adds its pairs (list order, pair_list.hpp), so the
// elements are split too: a *late* element (a ghost, or an owned element with a pair to a
// ghost) receives all its pair contributions in the ghost pass, in list order, and every other
// element receives all of them in the owned pass, which runs in list order. An owned pass pair
// with a late end keeps its result for the ghost pass.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbors/pair_list.hpp"

namespace floes {

struct ForceSplit {
  // The pair list is reordered into four ranges, each in the old (list) order:
  //   [0, owned_end)                         both elements owned, no image shift
  //   [owned_end, shifted_begin)             a ghost, no shift
  //   [shifted_begin, shifted_owned_end)     both owned, shifted
  //   [shifted_owned_end, size())            a ghost, shifted
  std::size_t owned_end = 0;
  std::size_t shifted_owned_end = 0;
  std::vector<std::uint8_t> late;  // per local element: 1 = its forces are added in the ghost pass
  std::size_t kept = 0;            // owned pass pairs with a late end (results kept, in order)
  std::size_t ghost_pairs = 0;     // pairs in the two ghost ranges
  // The pairs with a late end, in the old list order: their elements, which of them are late
  // (bit 0: i, bit 1: j), and where the ghost pass finds the pair's result (>= 0: slot among
  // the kept results; < 0: -1 - index among the ghost pairs, counted over the two ghost ranges
  // in order). One sequential array: the sums read nothing else but the results and forces.
  struct LateTerm {
    std::uint32_t i, j;
    std::int32_t source;
    std::uint32_t ends;
  };
  std::vector<LateTerm> late_terms;
};

/// split_pairs' working arrays, kept between windows: at 1M elements a window's pairs fill
/// tens of MB, and fresh arrays at every opening were mostly page faults.
struct SplitScratch {
  std::vector<std::uint8_t> ghost;
  std::vector<std::uint32_t> order, pos, u32;
  std::vector<std::int32_t> source;
  AlignedVector<std::uint32_t> pair_u32;  // the pair list's arrays
  AlignedVector<double> f64;
};

/// Reorders `pairs` and `pair_full` (local pair -> full index, permuted alike) into the four
/// ranges of ForceSplit and writes the split to `out` (its storage reused). `owned[k]` is 1
/// for the owned local elements; every pair must have at least one owned element.
void split_pairs(PairList& pairs, std::vector<std::uint32_t>& pair_full,
                 const std::vector<std::uint8_t>& owned, ForceSplit& out, SplitScratch& scratch);
/// The same with fresh storage.
ForceSplit split_pairs(PairList& pairs, std::vector<std::uint32_t>& pair_full,
                       const std::vector<std::uint8_t>& owned);

}  // namespace floes
