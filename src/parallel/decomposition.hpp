#pragma once
// Decomposition of the elements over ranks.
//
// The elements are kept in the order of the neighbor list's space-filling (Morton) curve, the
// same order on every rank (model.cpp: the state is replicated). Each rank owns one contiguous
// block of that order — a compact piece of space, since the curve is local — and does the
// per-element work of its block (the implicit half kicks, the column thermodynamics); the
// blocks are then gathered (Comm::allgather_blocks). Because each element's result depends
// only on that element's inputs, the answer does not depend on the number of ranks.
#include <cstddef>
#include <vector>

namespace floes {

/// Offsets of `parts` contiguous blocks of n items with sizes differing by at most one:
/// block r = [off[r], off[r + 1]), off[0] = 0, off[parts] = n.
std::vector<std::size_t> block_offsets(std::size_t n, int parts);

/// The block that holds item k (0 <= k < off.back()): the r with off[r] <= k < off[r + 1].
int block_of(const std::vector<std::size_t>& off, std::size_t k);

/// Contiguous blocks of equal total weight (w[k] ≥ 0, the cost of item k): block r ends at the
/// first item whose cumulative weight reaches (r + 1) / parts of the total. Deterministic.
std::vector<std::size_t> weighted_block_offsets(const std::vector<double>& w, int parts);

/// max over blocks of the block weight, divided by the mean block weight (1 = balanced).
double block_imbalance(const std::vector<double>& w, const std::vector<std::size_t>& offsets);

}  // namespace floes
